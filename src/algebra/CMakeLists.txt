target_link_libraries(hic_algebra PUBLIC Eigen3::Eigen)
target_sources(hic_algebra PRIVATE
  placeholder_algebra.cpp
)
