// A shared library without Porter's entry points, found in a plugin directory.
extern "C" __attribute__((visibility("default"))) int some_other_library_function() { return 42; }
