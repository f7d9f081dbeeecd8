// The translation unit that builds the test executables' shared precompiled header
// (tests/CMakeLists.txt, afo_test_pch): GoogleTest and the standard headers every test includes.
