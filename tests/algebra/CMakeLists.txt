hic_add_gtest(NAME test_algebra
  SOURCES
    test_polynomial.cpp
    test_rational.cpp
    test_impedance_class.cpp
    test_realization.cpp
    test_state_space.cpp
    test_impedance_parser.cpp
    test_duality.cpp
  LIBS hic_algebra)
