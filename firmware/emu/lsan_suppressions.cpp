// simavr keeps the names of its IRQs for the life of the process and never
// frees them; the leak checker of the sanitizer build is told so here, for
// every program that links the emulator (quietly: it is expected).
extern "C" const char *__lsan_default_suppressions();
extern "C" const char *__lsan_default_options();
extern "C" const char *__lsan_default_suppressions() { return "leak:libsimavr.so\n"; }
extern "C" const char *__lsan_default_options() { return "print_suppressions=0"; }
