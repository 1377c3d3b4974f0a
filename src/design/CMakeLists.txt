# Design math shared by the simulation and the analysis: the environment split Ze = Me s + Zr
# and the realisation of Zrem as an integrator plus a discrete filter.
target_link_libraries(hic_design PUBLIC hic_algebra hic_scenario)
target_sources(hic_design PRIVATE
  environment_split.cpp
  zrem_realization.cpp
)
