// The one source of papilio_test_pch, the target whose precompiled header
// every test target reuses (tests/CMakeLists.txt): it compiles nothing else.
