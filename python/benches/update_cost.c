/* The cost of one fdcc_controller_update call through the C ABI, per call
 * (median and 99th percentile), for comparison with the Python module's
 * (update_cost.py runs the same sequence). Usage: update_cost URDF [N]. */
#include <fdcc/fdcc.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int cmp(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static char *slurp(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  const long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *s = malloc((size_t)n + 1);
  if (s && fread(s, 1, (size_t)n, f) != (size_t)n) {
    free(s);
    s = NULL;
  }
  if (s) s[n] = '\0';
  fclose(f);
  return s;
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s URDF [N]\n", argv[0]);
    return 2;
  }
  const int n_calls = argc > 2 ? atoi(argv[2]) : 20000;
  char *urdf = slurp(argv[1]);
  fdcc_model *model = NULL;
  fdcc_controller *ctrl = NULL;
  const fdcc_params params = fdcc_params_default();
  if (!urdf || fdcc_model_from_urdf(urdf, "base_link", "tcp", &model) != FDCC_OK ||
      fdcc_controller_new(model, "tcp", "sensor_link", &params, &ctrl) != FDCC_OK) {
    fprintf(stderr, "setup failed: %s\n", fdcc_last_error());
    return 1;
  }
  double q[6] = {0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0};
  double q_cmd[6], qd_cmd[6];
  fdcc_controller_reset(ctrl, q, 6);
  const fdcc_wrench w = {{2.0, -1.0, 3.0}, {0.1, 0.0, -0.1}};
  double *t = malloc(sizeof(double) * (size_t)n_calls);
  for (int k = -2000; k < n_calls; ++k) {
    struct timespec a, b;
    clock_gettime(CLOCK_MONOTONIC, &a);
    const fdcc_status s = fdcc_controller_update(ctrl, q, 6, &w, 0.008, q_cmd, qd_cmd);
    clock_gettime(CLOCK_MONOTONIC, &b);
    if (s != FDCC_OK) {
      fprintf(stderr, "update failed: %s\n", fdcc_last_error());
      return 1;
    }
    memcpy(q, q_cmd, sizeof q);
    if (k >= 0) t[k] = (double)(b.tv_sec - a.tv_sec) * 1e6 + (double)(b.tv_nsec - a.tv_nsec) * 1e-3;
  }
  qsort(t, (size_t)n_calls, sizeof(double), cmp);
  printf("C ABI       median %.2f us  p99 %.2f us  (%d calls, UR10, defaults, period 8 ms)\n", t[n_calls / 2],
         t[(int)(0.99 * n_calls)], n_calls);
  free(t);
  free(urdf);
  fdcc_controller_free(ctrl);
  fdcc_model_free(model);
  return 0;
}
