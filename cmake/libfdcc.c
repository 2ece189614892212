/* libfdcc.so is linked from libfdcc.a (see CMakeLists.txt); CMake wants a
 * source file for a shared library target, and this one adds nothing. */
typedef int fdcc_shared_library_has_no_code_of_its_own;
