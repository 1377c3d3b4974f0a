hic_add_gtest(NAME test_model_arm SOURCES revolute_prismatic_arm_test.cpp LIBS hic_model)
hic_add_gtest(NAME test_model_surface SOURCES surface_with_hole_test.cpp LIBS hic_model)
hic_add_gtest(NAME test_model_serial_chain SOURCES serial_chain_test.cpp urdf_chain_test.cpp
              articulated_chain_test.cpp random_chain_test.cpp
              chain_loading_test.cpp
              LIBS hic_model)
hic_add_gtest(NAME test_model_point_contact SOURCES point_contact_test.cpp LIBS hic_model)
hic_add_gtest(NAME test_model_peg_contact SOURCES peg_contact_test.cpp LIBS hic_model)
hic_add_gtest(NAME test_model_rigid_tool SOURCES rigid_tool_test.cpp LIBS hic_model)
hic_add_gtest(NAME test_model_urdf_validation SOURCES urdf_validation_test.cpp LIBS hic_model)
hic_add_gtest(NAME test_model_pose SOURCES orientation_error_test.cpp pose_jacobian_test.cpp
              LIBS hic_model)
hic_add_gtest(NAME test_model_pose_inner_loop SOURCES pose_inner_loop_test.cpp LIBS hic_model)
hic_add_gtest(NAME test_model_panda SOURCES panda_model_test.cpp LIBS hic_model)
