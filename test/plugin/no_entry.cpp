// A shared library that is no elbench plugin: it lacks the entry point.
extern "C" int not_an_elbench_plugin() { return 42; }
