// Compiles the tests' precompiled header (tests/CMakeLists.txt, veer_test_pch).
