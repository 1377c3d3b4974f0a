add_subdirectory(diff)
add_subdirectory(check_duality)
add_subdirectory(validate)
