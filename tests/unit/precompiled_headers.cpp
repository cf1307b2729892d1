// The source of psph_test_pch (tests/CMakeLists.txt), the target whose precompiled headers every
// test program reuses; it defines nothing.
