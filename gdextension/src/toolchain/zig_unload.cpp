// What a Linux library must do when it is unloaded, and a library linked by
// zig (the package's Linux builds) does not do on its own: hand its statics'
// destructors, registered with the C library as they were constructed, back
// to be run now. GCC's crtbeginS.o makes that call in every library it
// links; without it the destructors stay registered and run at the exit of
// the process, after Godot has unloaded the library, and Godot crashes on
// every exit. Where crtbeginS makes the call too, the second one finds
// nothing left to run.
#if defined(__linux__)

extern "C" {
// The address that names this library to __cxa_atexit (C++ ABI 3.3.5).
extern void *__dso_handle;
void __cxa_finalize(void *dso);
}

namespace {

__attribute__((destructor)) void run_destructors_on_unload() {
	__cxa_finalize(&__dso_handle);
}

} // namespace

#endif
