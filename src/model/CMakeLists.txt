target_link_libraries(hic_model PUBLIC Eigen3::Eigen)
target_sources(hic_model PRIVATE
  placeholder_model.cpp
)
