/* Proves the sanitizer is really linked: a heap-buffer-overflow that
 * AddressSanitizer must report (ctest expects its report). */
#include <stdlib.h>

int main(int argc, char **argv) {
  volatile char *p = malloc(8);
  (void)argv;
  p[8 + argc - 1] = 1;
  free((void *)p);
  return 0;
}
