target_link_libraries(hic_model PUBLIC Eigen3::Eigen urdfdom::urdfdom_model ${orocos_kdl_LIBRARIES})
target_include_directories(hic_model SYSTEM PUBLIC ${orocos_kdl_INCLUDE_DIRS})
target_sources(hic_model PRIVATE
  articulated_chain.cpp
  contact_geometry/peg_contact.cpp
  contact_geometry/point_contact.cpp
  contact_geometry/solid.cpp
  operational_space.cpp
  orientation_error.cpp
  revolute_prismatic_arm.cpp
  rigid_tool.cpp
  serial_chain.cpp
  surface_with_hole.cpp
  urdf_chain.cpp
  urdf_library.cpp
  urdf_validation.cpp
)
# TinyXML (urdfdom's parser, libtinyxml-dev) reads the raw URDF values urdfdom drops.
find_library(HIC_TINYXML_LIBRARY tinyxml REQUIRED)
target_link_libraries(hic_model PRIVATE ${HIC_TINYXML_LIBRARY})
