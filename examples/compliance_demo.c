/*
 * compliance_demo.c: the FDCC controller from C on a simulated UR10.
 *
 * A position-controlled UR10 (125 Hz, first-order servo lag of 20 ms) is
 * given a target 50 mm along x, then pushed with 15 N along y for one
 * second. The program prints the tool's motion and exits 0 if the target is
 * reached and the push was yielded to by about F / c = 30 mm.
 *
 *   compliance_demo_c [path/to/ur10.urdf]
 */
#include <fdcc/fdcc.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define DOF 6

static char *read_file(const char *path) {
  FILE *f = fopen(path, "rb");
  long size;
  char *text;
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  size = ftell(f);
  fseek(f, 0, SEEK_SET);
  text = malloc((size_t)size + 1);
  if (text && fread(text, 1, (size_t)size, f) != (size_t)size) {
    free(text);
    text = NULL;
  }
  if (text) text[size] = '\0';
  fclose(f);
  return text;
}

/* v_sensor = R(q)^T v_base for the unit quaternion q = (x, y, z, w). */
static void to_sensor_frame(const double q[4], const double v[3], double out[3]) {
  double x = q[0], y = q[1], z = q[2], w = q[3];
  double r[3][3];
  int i;
  r[0][0] = 1 - 2 * (y * y + z * z); r[0][1] = 2 * (x * y - z * w); r[0][2] = 2 * (x * z + y * w);
  r[1][0] = 2 * (x * y + z * w); r[1][1] = 1 - 2 * (x * x + z * z); r[1][2] = 2 * (y * z - x * w);
  r[2][0] = 2 * (x * z - y * w); r[2][1] = 2 * (y * z + x * w); r[2][2] = 1 - 2 * (x * x + y * y);
  for (i = 0; i < 3; ++i) out[i] = r[0][i] * v[0] + r[1][i] * v[1] + r[2][i] * v[2];
}

static int fail(const char *what, fdcc_status status) {
  fprintf(stderr, "%s failed (%d): %s\n", what, (int)status, fdcc_last_error());
  return 1;
}

int main(int argc, char **argv) {
  const char *path = argc > 1 ? argv[1] : "robots/ur10.urdf";
  const double period = 1.0 / 125.0, lag = 0.02;
  double q_meas[DOF] = {0.3, -1.2, 1.5, -1.9, -1.57, 0.2};
  double q_cmd[DOF];
  double y_pushed = 0.0;
  fdcc_model *model = NULL;
  fdcc_controller *ctrl = NULL;
  fdcc_params params = fdcc_params_default();
  fdcc_state state, start;
  fdcc_pose target;
  fdcc_status s;
  int k, i, ok;
  char *urdf = read_file(path);

  if (!urdf) {
    fprintf(stderr, "cannot read %s\n", path);
    return 1;
  }
  printf("libfdcc %s (ABI %u)\n", fdcc_version(), (unsigned)fdcc_abi_version());
  s = fdcc_model_from_urdf(urdf, "base_link", "tcp", &model);
  free(urdf);
  if (s != FDCC_OK) return fail("fdcc_model_from_urdf", s);
  s = fdcc_controller_new(model, "tcp", "sensor_link", &params, &ctrl);
  if (s != FDCC_OK) return fail("fdcc_controller_new", s);
  if ((s = fdcc_controller_reset(ctrl, q_meas, DOF)) != FDCC_OK) return fail("reset", s);
  fdcc_controller_state(ctrl, &start);
  target = start.pose;
  target.position[0] += 0.05;
  if ((s = fdcc_controller_set_target_pose(ctrl, &target)) != FDCC_OK) return fail("set_target_pose", s);

  printf("%6s %8s %8s %8s   (tool motion in mm)\n", "t [s]", "x", "y", "z");
  for (k = 0; k < 6 * 125; ++k) {
    double t = k * period;
    fdcc_wrench push = {{0, 0, 0}, {0, 0, 0}};
    if (t >= 3.0 && t < 4.0) {
      /* A hand pushes the tool with 15 N along base y. */
      fdcc_pose sensor;
      const double f_base[3] = {0.0, 15.0, 0.0};
      if ((s = fdcc_model_link_pose(model, "sensor_link", q_meas, DOF, &sensor)) != FDCC_OK) return fail("link_pose", s);
      to_sensor_frame(sensor.orientation, f_base, push.force);
    }
    s = fdcc_controller_update(ctrl, q_meas, DOF, &push, period, q_cmd, NULL);
    if (s != FDCC_OK) return fail("fdcc_controller_update", s);
    /* The robot's servo follows the command with a first-order lag. */
    for (i = 0; i < DOF; ++i) q_meas[i] += (q_cmd[i] - q_meas[i]) * (1.0 - exp(-period / lag));
    fdcc_controller_state(ctrl, &state);
    if (fabs(t - 3.99) < period / 2) y_pushed = state.pose.position[1] - start.pose.position[1];
    if (k % 63 == 0) {
      printf("%6.2f %8.2f %8.2f %8.2f\n", t, 1e3 * (state.pose.position[0] - start.pose.position[0]),
             1e3 * (state.pose.position[1] - start.pose.position[1]),
             1e3 * (state.pose.position[2] - start.pose.position[2]));
    }
  }
  ok = fabs(state.pose.position[0] - target.position[0]) < 1e-3 && fabs(y_pushed) > 0.015;
  printf("target reached: %s; yielded %.1f mm to the 15 N push\n", ok ? "yes" : "NO", 1e3 * y_pushed);
  fdcc_controller_free(ctrl);
  fdcc_model_free(model);
  return ok ? 0 : 1;
}
