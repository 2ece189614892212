/* libFuzzer target: the URDF loader through the C ABI. The first two bytes
 * pick the base and tip link names, the rest is the URDF text. A model that
 * loads is exercised (FK, Jacobian, dynamics, a controller). A caught panic
 * (FDCC_ERR_PANIC) counts as a crash: the library must not panic at all. */
#include <fdcc/fdcc.h>

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const kNames[] = {"base_link", "tcp",     "tool0", "world", "sensor_link",
                                     "link_1",    "l1",      "tip",   "a",     "shoulder_link"};

static void check(fdcc_status s, const char *what) {
  if (s == FDCC_ERR_PANIC) {
    fprintf(stderr, "%s panicked: %s\n", what, fdcc_last_error());
    abort();
  }
  if (s != FDCC_OK && fdcc_last_error()[0] == '\0') {
    fprintf(stderr, "%s failed without a message\n", what);
    abort();
  }
}

static void require_finite(const double *v, size_t n, const char *what) {
  for (size_t i = 0; i < n; ++i) {
    if (!isfinite(v[i])) {
      fprintf(stderr, "%s returned a non-finite value\n", what);
      abort();
    }
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size < 2) return 0;
  const char *base = kNames[data[0] % 10];
  const char *tip = kNames[data[1] % 10];
  char *xml = malloc(size - 1);
  memcpy(xml, data + 2, size - 2);
  xml[size - 2] = '\0';
  fdcc_model *model = NULL;
  fdcc_status s = fdcc_model_from_urdf(xml, base, tip, &model);
  check(s, "fdcc_model_from_urdf");
  free(xml);
  if (s != FDCC_OK) {
    if (model != NULL) abort(); /* outputs only on success */
    return 0;
  }
  size_t n = 0;
  check(fdcc_model_dof(model, &n), "dof");
  if (n > 0 && n <= 64) {
    double *q = calloc(n, sizeof(double)), *qd = calloc(n, sizeof(double)), *out = calloc(6 * n + n * n, sizeof(double));
    const double g[3] = {0.0, 0.0, -9.81};
    fdcc_pose pose;
    for (size_t i = 0; i < n; ++i) q[i] = 0.1 * (double)(i + 1);
    s = fdcc_model_forward_kinematics(model, q, n, &pose);
    check(s, "forward_kinematics");
    if (s == FDCC_OK) require_finite(pose.position, 3, "forward_kinematics");
    check(fdcc_model_jacobian(model, q, n, out), "jacobian");
    check(fdcc_model_mass_matrix(model, q, n, out), "mass_matrix");
    check(fdcc_model_inverse_dynamics(model, q, qd, qd, g, n, out), "inverse_dynamics");
    check(fdcc_model_forward_dynamics(model, q, qd, qd, g, n, out), "forward_dynamics");
    fdcc_params params = fdcc_params_default();
    fdcc_controller *ctrl = NULL;
    s = fdcc_controller_new(model, tip, base, &params, &ctrl);
    check(s, "controller_new");
    if (s == FDCC_OK) {
      const fdcc_wrench push = {{5.0, -3.0, 2.0}, {0.1, 0.0, -0.2}};
      for (int k = 0; k < 5; ++k) {
        s = fdcc_controller_update(ctrl, q, n, &push, 0.008, q, qd);
        check(s, "update");
        if (s == FDCC_OK) require_finite(q, n, "update");
      }
    }
    fdcc_controller_free(ctrl);
    free(q);
    free(qd);
    free(out);
  }
  fdcc_model_free(model);
  return 0;
}
