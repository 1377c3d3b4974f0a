# VSMFC and computed torque on the revolute-prismatic arm (docs/vsmfc.md).
hic_add_gtest(NAME test_vsmfc_controller SOURCES test_vsmfc.cpp LIBS hic_io hic_engine)
