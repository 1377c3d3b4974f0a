target_link_libraries(hic_algebra PUBLIC Eigen3::Eigen)
target_sources(hic_algebra PRIVATE
  polynomial.cpp
  rational.cpp
  impedance_class.cpp
  realization.cpp
  state_space.cpp
  impedance_parser.cpp
  duality.cpp
)
