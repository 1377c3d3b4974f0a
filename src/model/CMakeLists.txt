target_link_libraries(hic_model PUBLIC Eigen3::Eigen)
target_sources(hic_model PRIVATE
  revolute_prismatic_arm.cpp
  surface_with_hole.cpp
)
