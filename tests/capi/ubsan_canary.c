/* Proves UndefinedBehaviorSanitizer is linked: a signed overflow it must report. */
#include <limits.h>
#include <stdio.h>

int main(int argc, char **argv) {
  volatile int x = INT_MAX;
  (void)argv;
  x = x + argc;
  printf("%d\n", x);
  return 0;
}
