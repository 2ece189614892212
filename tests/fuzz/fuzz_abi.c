/* libFuzzer target: arbitrary sequences of controller calls with arbitrary
 * numbers (the input's bytes read as doubles: NaN, Inf, denormals, huge and
 * negative periods, targets at infinity, parameter changes mid-motion).
 * Invariants: no panic; a successful update writes finite commands that
 * keep the no-jump rule's position part (each joint within its velocity
 * limit times the period of the last command, never further outside a
 * position limit; or exactly the measured joints at rest, a re-sync); a
 * rejected call leaves the command untouched. Set FDCC_FUZZ_URDF to the
 * UR10 URDF. */
#include <fdcc/fdcc.h>

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DOF 6

static fdcc_model *g_model = NULL;
static double g_lower[DOF], g_upper[DOF], g_velocity[DOF];

int LLVMFuzzerInitialize(int *argc, char ***argv) {
  (void)argc;
  (void)argv;
  const char *path = getenv("FDCC_FUZZ_URDF");
  FILE *f = path ? fopen(path, "rb") : NULL;
  if (!f) {
    fprintf(stderr, "set FDCC_FUZZ_URDF to robots/ur10.urdf\n");
    abort();
  }
  fseek(f, 0, SEEK_END);
  long len = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *xml = malloc((size_t)len + 1);
  if (fread(xml, 1, (size_t)len, f) != (size_t)len) abort();
  xml[len] = '\0';
  fclose(f);
  if (fdcc_model_from_urdf(xml, "base_link", "tcp", &g_model) != FDCC_OK) abort();
  free(xml);
  for (size_t i = 0; i < DOF; ++i) {
    if (fdcc_model_joint_limits(g_model, i, &g_lower[i], &g_upper[i], &g_velocity[i], NULL) != FDCC_OK) abort();
  }
  return 0;
}

struct Reader {
  const uint8_t *data;
  size_t size, at;
};

static double next_double(struct Reader *r) {
  double v = 0.0;
  if (r->at + 8 <= r->size) {
    memcpy(&v, r->data + r->at, 8);
    r->at += 8;
  } else {
    r->at = r->size;
  }
  return v;
}

static uint8_t next_byte(struct Reader *r) { return r->at < r->size ? r->data[r->at++] : 0; }

/* A double that is usually sensible: raw bits 1 in 4 times, else scaled. */
static double next_value(struct Reader *r, double scale) {
  uint8_t mode = next_byte(r);
  double raw = next_double(r);
  if (mode % 4 == 0) return raw;
  if (!isfinite(raw)) return raw;
  return scale * tanh(raw);
}

static void command(fdcc_controller *c, double q[DOF], double qd[DOF]) {
  if (fdcc_controller_command(c, q, qd, DOF) != FDCC_OK) abort();
}

/* The position part of the no-jump rule for an accepted update. */
static void check_rule(fdcc_controller *c, const double before[DOF], const double measured[DOF], double period,
                       const double q[DOF], const double qd[DOF]) {
  int resync = 1;
  for (int i = 0; i < DOF; ++i) resync = resync && q[i] == measured[i] && qd[i] == 0.0;
  if (resync) return;
  fdcc_params p;
  if (fdcc_controller_get_params(c, &p) != FDCC_OK) abort();
  for (int i = 0; i < DOF; ++i) {
    const double vmax = fmin(g_velocity[i], p.max_joint_velocity);
    const double moved = fabs(q[i] - before[i]);
    if (moved > vmax * period * (1.0 + 1e-9) + 1e-12 || fabs(qd[i]) > vmax * (1.0 + 1e-12)) {
      fprintf(stderr, "joint %d moved %.17g in %.17g s (velocity %.17g, limit %.17g)\n", i, moved, period, qd[i],
              vmax);
      abort();
    }
    if (q[i] > fmax(g_upper[i], before[i]) || q[i] < fmin(g_lower[i], before[i])) {
      fprintf(stderr, "joint %d went further outside its limits: %.17g -> %.17g\n", i, before[i], q[i]);
      abort();
    }
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  struct Reader r = {data, size, 0};
  fdcc_params params = fdcc_params_default();
  fdcc_controller *ctrl = NULL;
  if (fdcc_controller_new(g_model, "tcp", "sensor_link", &params, &ctrl) != FDCC_OK) abort();
  double q[DOF] = {0.3, -1.2, 1.5, -1.9, -1.57, 0.2}, qd[DOF];
  if (fdcc_controller_reset(ctrl, q, DOF) != FDCC_OK) abort();
  while (r.at < r.size) {
    double before[DOF], before_qd[DOF], after[DOF], after_qd[DOF];
    command(ctrl, before, before_qd);
    fdcc_status s = FDCC_OK;
    switch (next_byte(&r) % 8) {
      case 0: {
        double measured[DOF];
        for (int i = 0; i < DOF; ++i) measured[i] = before[i] + next_value(&r, 0.05);
        fdcc_wrench w;
        for (int i = 0; i < 3; ++i) w.force[i] = next_value(&r, 1e4);
        for (int i = 0; i < 3; ++i) w.torque[i] = next_value(&r, 1e3);
        double period = next_value(&r, 0.05);
        s = fdcc_controller_update(ctrl, measured, DOF, &w, period, q, qd);
        if (s == FDCC_OK) {
          for (int i = 0; i < DOF; ++i)
            if (!isfinite(q[i]) || !isfinite(qd[i])) abort();
          check_rule(ctrl, before, measured, period, q, qd);
        }
        break;
      }
      case 1: {
        fdcc_pose p;
        for (int i = 0; i < 3; ++i) p.position[i] = next_value(&r, 3.0);
        for (int i = 0; i < 4; ++i) p.orientation[i] = next_value(&r, 1.0);
        s = fdcc_controller_set_target_pose(ctrl, &p);
        break;
      }
      case 2: {
        fdcc_wrench w;
        for (int i = 0; i < 3; ++i) w.force[i] = next_value(&r, 200.0);
        for (int i = 0; i < 3; ++i) w.torque[i] = next_value(&r, 20.0);
        s = fdcc_controller_set_target_wrench(ctrl, &w);
        break;
      }
      case 3: {
        fdcc_params p = fdcc_params_default();
        double *fields[] = {&p.link_mass, &p.end_effector_mass, &p.stiffness[0], &p.stiffness[4],
                            &p.damping[1], &p.damping[5], &p.pd_p[2], &p.pd_d[3], &p.internal_rate,
                            &p.max_period, &p.max_joint_velocity, &p.end_effector_inertia[3],
                            &p.nullspace_stiffness, &p.max_cartesian_velocity[0], &p.max_cartesian_velocity[1],
                            &p.max_spring_wrench[0], &p.workspace_min[0], &p.workspace_max[2]};
        uint8_t which = next_byte(&r) % 18;
        *fields[which] = next_value(&r, 1000.0);
        p.exact_force_control = next_byte(&r) % 2;
        p.workspace_enabled = next_byte(&r) % 2;
        if (next_byte(&r) % 2) {
          s = fdcc_controller_set_params(ctrl, &p);
        } else {
          /* One parameter by its path in the table, any value. */
          fdcc_param_info info;
          if (fdcc_param_info_at(next_byte(&r) % fdcc_param_count(), &info) != FDCC_OK) abort();
          s = fdcc_controller_set_param(ctrl, info.path, next_value(&r, 1000.0));
          if (s != FDCC_OK && s != FDCC_ERR_INVALID_PARAM) {
            fprintf(stderr, "set_param %s: %d %s\n", info.path, (int)s, fdcc_last_error());
            abort();
          }
          if (s == FDCC_ERR_INVALID_PARAM && fdcc_last_error_parameter() == NULL) {
            fprintf(stderr, "a rejected %s names no parameter: %s\n", info.path, fdcc_last_error());
            abort();
          }
        }
        break;
      }
      case 4:
        s = fdcc_controller_tare(ctrl);
        break;
      case 5: {
        double reset_q[DOF];
        for (int i = 0; i < DOF; ++i) reset_q[i] = next_value(&r, 3.0);
        s = fdcc_controller_reset(ctrl, reset_q, DOF);
        break;
      }
      case 6: {
        fdcc_state st;
        s = fdcc_controller_state(ctrl, &st);
        if (next_byte(&r) % 2) {
          double rest[DOF];
          for (int i = 0; i < DOF; ++i) rest[i] = next_value(&r, 3.0);
          s = fdcc_controller_set_posture(ctrl, next_byte(&r) % 4 ? rest : NULL, next_byte(&r) % 4 ? DOF : 0);
        }
        break;
      }
      default: {
        double sq[DOF], sqd[DOF];
        for (int i = 0; i < DOF; ++i) sq[i] = next_value(&r, 3.0);
        for (int i = 0; i < DOF; ++i) sqd[i] = next_value(&r, 2.0);
        s = fdcc_controller_set_state(ctrl, sq, sqd, DOF);
        break;
      }
    }
    if (s == FDCC_ERR_PANIC || s == FDCC_ERR_POISONED) {
      fprintf(stderr, "panic: %s\n", fdcc_last_error());
      abort();
    }
    if (s != FDCC_OK) {
      command(ctrl, after, after_qd);
      if (memcmp(before, after, sizeof before) != 0 || memcmp(before_qd, after_qd, sizeof before_qd) != 0) {
        fprintf(stderr, "a rejected call (%d: %s) changed the command\n", (int)s, fdcc_last_error());
        abort();
      }
    }
  }
  fdcc_controller_free(ctrl);
  return 0;
}
