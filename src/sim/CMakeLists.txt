target_link_libraries(hic_sim PUBLIC hic_algebra hic_model hic_expr hic_scenario SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared)
target_sources(hic_sim PRIVATE
  placeholder_sim.cpp
)
