// A shared library that is not a Trestle plugin: it exports no entry point.
extern "C" __attribute__((visibility("default"))) int not_a_trestle_plugin() { return 0; }
