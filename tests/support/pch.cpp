// The translation unit of furrow_test_pch, whose precompiled headers every test executable
// reuses (cmake/FurrowTarget.cmake). It defines nothing.
