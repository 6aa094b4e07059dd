/* The closed-loop simulation engine: N simulations of one task in lockstep, no Python per step.
 *
 * Shipped C (not generated): it calls a model library's batched kernels through function pointers
 * (forward dynamics for the plant, motor torques for the model-based controllers, direct kinematics
 * for the TCP error), so one engine serves every generated model. State and work arrays are laid
 * out as the kernels read them: element j of simulation i at [j * n + i] (simulations fastest).
 *
 * Per control period [t_k, t_k+1] (ticks given by the caller) the plant is integrated by
 * `substeps` classical Runge-Kutta (RK4) steps. The controller runs either
 *  - discrete: once per tick from the state sampled at t_k; its command acts from t_k+delay and
 *    is held (zero-order hold) over the period, through an optional first-order current-loop lag
 *    solved exactly (the held command is constant over the period), or
 *  - continuous: at every Runge-Kutta stage from the stage's state and reference.
 * The torque the plant receives is the command (or the lag's output) clipped to each motor's
 * peak torque at its instantaneous speed (a piecewise-linear curve, 0 beyond its last speed).
 *
 * The reference (q, qd, qdd) and the controller's nominal payload come sampled on the stage grid:
 * index 2 (k substeps + s) + {0, 1, 2} is the start, the middle and the end of substep s of
 * period k.
 */

#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "closed_loop.h"

/* f over the n simulations: k inputs laid out as the engine's arrays, then the model blocks (one
 * row for all: sample stride 0). */
static int call(const ss_simulation* s, ss_batch_fn f, const double* const* in, int k, double* out, long n) {
  const double* all[9];
  long ss[9], es[9];
  for (int b = 0; b < k; ++b) all[b] = in[b], ss[b] = 1, es[b] = n;
  for (long m = 0; m < s->model_blocks; ++m) all[k + m] = s->model_block[m], ss[k + m] = 0, es[k + m] = 1;
  return f(all, ss, es, out, 1, n, n);
}

/* The motor speeds of state x (12 x n). */
static void motor_speeds(const ss_simulation* s, ss_work* w, const double* x) {
  const long n = s->n;
  for (int r = 0; r < 6; ++r) {
    double* restrict out = w->speed + r * n;
    for (long i = 0; i < n; ++i) out[i] = 0.0;
    for (int c = 0; c < 6; ++c) {
      const double* restrict g = s->motor_from_actuator + (r * 6 + c) * n;
      const double* restrict v = x + (6 + c) * n;
      for (long i = 0; i < n; ++i) out[i] += g[i] * v[i];
    }
  }
}

/* The controller's command (6 x n) for state x at stage-grid index g. */
static int control(const ss_simulation* s, ss_work* w, const double* x, long g, double* command) {
  const long n = s->n;
  const double* qr = s->q_ref + 6 * g;
  const double* qdr = s->qd_ref + 6 * g;
  const double* qddr = s->qdd_ref + 6 * g;
  if (w->any_model) {
    for (long i = 0; i < n; ++i) {
      const int ct = s->controller[i] == SS_COMPUTED_TORQUE;
      for (int j = 0; j < 6; ++j) {
        const double q = x[j * n + i], qd = x[(6 + j) * n + i];
        const double kp = s->kp[j * n + i], kd = s->kd[j * n + i];
        w->mq[j * n + i] = ct ? q : qr[j];
        w->mq[(6 + j) * n + i] = ct ? qd : qdr[j];
        w->u[j * n + i] = ct ? qddr[j] + kd * (qdr[j] - qd) + kp * (qr[j] - q) : qddr[j];
      }
      w->mdrive[i] = s->payload_ref_kg[g];
    }
    const double* in[5] = {w->mq, w->mq + 6 * n, w->u, w->mdrive, s->model_friction};
    if (call(s, s->motor_torques, in, 5, w->model_t, n)) return 1;
  }
  for (long i = 0; i < n; ++i) {
    const int kind = s->controller[i];
    if (kind == SS_COMPUTED_TORQUE) {
      for (int j = 0; j < 6; ++j) command[j * n + i] = w->model_t[j * n + i];
      continue;
    }
    if (kind == SS_UNPOWERED) {
      for (int j = 0; j < 6; ++j) command[j * n + i] = 0.0;
      continue;
    }
    double e[6], ed[6];
    for (int j = 0; j < 6; ++j) {
      e[j] = qr[j] - x[j * n + i];
      ed[j] = qdr[j] - x[(6 + j) * n + i];
    }
    for (int r = 0; r < 6; ++r) {
      double em = 0.0, edm = 0.0;
      for (int c = 0; c < 6; ++c) {
        const double g_rc = s->motor_from_actuator[(r * 6 + c) * n + i];
        em += g_rc * e[c];
        edm += g_rc * ed[c];
      }
      const double pd = s->kp[r * n + i] * em + s->kd[r * n + i] * edm;
      command[r * n + i] = kind == SS_PD_FF ? w->model_t[r * n + i] + pd : pd;
    }
  }
  return 0;
}

/* The torque limit (each motor's peak curve at |speed|, linear between its points, 0 beyond the
 * last) and the clipped torque for the target, at the motor speeds in w->speed; branch-free over
 * the simulations so that it vectorises. */
static void saturate(const ss_simulation* s, ss_work* w) {
  const long n = s->n, p = s->curve_points;
  for (int j = 0; j < 6; ++j) {
    const double* restrict v = s->curve_speed_rad_s + j * p * n;
    const double* restrict t = s->curve_torque_nm + j * p * n;
    const double* restrict k = s->curve_slope + j * p * n;
    const double* restrict speed = w->speed + j * n;
    const double* restrict target = w->target + j * n;
    double* restrict limit = w->limit + j * n;
    double* restrict torque = w->torque + j * n;
    for (long i = 0; i < n; ++i) {
      const double a = fabs(speed[i]);
      double peak = t[i];
      for (long m = 0; m < p; ++m) {
        const double from = v[m * n + i];
        peak = a > from ? t[m * n + i] + k[m * n + i] * (a - from) : peak;
      }
      peak = a > v[(p - 1) * n + i] * (1.0 + 1e-12) ? 0.0 : peak;
      limit[i] = peak;
      const double x = target[i];
      const double clipped = x > peak ? peak : (x < -peak ? -peak : x);
      torque[i] = s->saturate[i] ? clipped : x;
    }
  }
}

/* The lag's output dt after the tick, toward the held command. */
static void lagged(const ss_simulation* s, ss_work* w, double dt) {
  const long n = s->n;
  for (long i = 0; i < n; ++i) {
    const double tau = s->current_lag_s[i];
    const double decay = tau > 0.0 ? exp(-dt / tau) : 0.0;
    for (int j = 0; j < 6; ++j) {
      const double c = w->held[j * n + i];
      w->target[j * n + i] = c + (w->lag[j * n + i] - c) * decay;
    }
  }
}

/* dx = f(x) at stage-grid index g, dt after the tick. */
static int derivative(const ss_simulation* s, ss_work* w, const double* x, long g, double dt, double* dx) {
  const long n = s->n;
  motor_speeds(s, w, x);
  if (s->discrete) {
    lagged(s, w, dt);
  } else if (control(s, w, x, g, w->target)) {
    return 1;
  }
  saturate(s, w);
  for (long i = 0; i < n; ++i) {
    const double p = s->plant_payload_kg[i];
    w->pdrive[i] = isnan(p) ? s->payload_ref_kg[g] : p;
  }
  const double* in[5] = {x, x + 6 * n, w->torque, w->pdrive, s->plant_friction};
  if (call(s, s->forward_dynamics, in, 5, dx + 6 * n, n)) return 1;
  memcpy(dx, x + 6 * n, sizeof(double) * 6 * n);
  return 0;
}

/* The figures at tick k: errors, saturation, peaks, and the history row. */
static int record(const ss_simulation* s, ss_work* w, long k) {
  const long n = s->n;
  const double* in[1] = {w->y};
  if (call(s, s->direct_kinematics, in, 1, w->dk, n)) return 1;
  const double* ref = s->tcp_ref_m + 3 * k;
  const double h = k > 0 ? s->tick_s[k] - s->tick_s[k - 1] : 0.0;
  for (long i = 0; i < n; ++i) {
    if (s->failed_tick[i] >= 0) continue;
    double e2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double d = w->dk[s->dk_tcp[a] * n + i] - ref[a];
      e2 += d * d;
    }
    const double e = sqrt(e2);
    if (!(e <= s->tcp_error_peak_m[i])) s->tcp_error_peak_m[i] = e;
    if (k > 0) s->tcp_error_square_integral[i] += 0.5 * h * (w->e_prev[i] + e2);
    w->e_prev[i] = e2;
    for (int j = 0; j < 6; ++j) {
      const double limit = w->limit[j * n + i];
      const double sat = fabs(w->target[j * n + i]) > limit * (1.0 + 1e-12) ? 1.0 : 0.0;
      if (k > 0) s->saturated_s[j * n + i] += 0.5 * h * (w->s_prev[j * n + i] + sat);
      w->s_prev[j * n + i] = sat;
      const double t = fabs(w->torque[j * n + i]);
      if (t > s->torque_peak_nm[j * n + i]) s->torque_peak_nm[j * n + i] = t;
    }
  }
  if (s->history) {
    double* row = s->history + k * 36 * n;
    memcpy(row, w->y, sizeof(double) * 12 * n);
    memcpy(row + 12 * n, s->discrete ? w->held : w->target, sizeof(double) * 6 * n);
    memcpy(row + 18 * n, w->torque, sizeof(double) * 6 * n);
    memcpy(row + 24 * n, w->limit, sizeof(double) * 6 * n);
    memcpy(row + 30 * n, w->speed, sizeof(double) * 6 * n);
  }
  return 0;
}

/* The figures at the tick: the target there (discrete: the current loop's output as the period
 * starts, the held command itself without a lag; continuous: the controller's), the clip, and the
 * record. */
static int at_tick(const ss_simulation* s, ss_work* w, long k) {
  motor_speeds(s, w, w->y);
  if (s->discrete) {
    lagged(s, w, 0.0);
  } else if (control(s, w, w->y, 2 * k * s->substeps, w->target)) {
    return 1;
  }
  saturate(s, w);
  return record(s, w, k);
}

/* A non-finite new state marks its simulation failed in period k; it is then held still. */
static void quarantine(const ss_simulation* s, const double* dx, long k) {
  const long n = s->n;
  for (long i = 0; i < n; ++i) {
    int bad = 0;
    for (int j = 0; j < 12; ++j) bad |= !isfinite(dx[j * n + i]);
    if (bad && s->failed_tick[i] < 0) s->failed_tick[i] = k;
  }
}

static int step(const ss_simulation* s, ss_work* w, long k, long sub, double h, double t_in_period) {
  const long n = s->n, m = 12 * n;
  const long g = 2 * (k * s->substeps + sub);
  double *y = w->y, *x = w->stage;
  if (derivative(s, w, y, g, t_in_period, w->k[0])) return 1;
  for (long e = 0; e < m; ++e) x[e] = y[e] + 0.5 * h * w->k[0][e];
  if (derivative(s, w, x, g + 1, t_in_period + 0.5 * h, w->k[1])) return 1;
  for (long e = 0; e < m; ++e) x[e] = y[e] + 0.5 * h * w->k[1][e];
  if (derivative(s, w, x, g + 1, t_in_period + 0.5 * h, w->k[2])) return 1;
  for (long e = 0; e < m; ++e) x[e] = y[e] + h * w->k[2][e];
  if (derivative(s, w, x, g + 2, t_in_period + h, w->k[3])) return 1;
  for (long e = 0; e < m; ++e)
    x[e] = y[e] + h / 6.0 * (w->k[0][e] + 2.0 * w->k[1][e] + 2.0 * w->k[2][e] + w->k[3][e]);
  quarantine(s, x, k);
  for (long j = 0; j < 12; ++j)
    for (long i = 0; i < n; ++i)
      if (s->failed_tick[i] < 0) y[j * n + i] = x[j * n + i];
  return 0;
}

static double* take(double** cursor, long count) {
  double* p = *cursor;
  *cursor += count;
  return p;
}

/* Runs the simulations; returns 0, 1 when a kernel cannot allocate, 2 when this one cannot. */
SS_EXPORT int ss_simulate(ss_simulation* s) {
  const long n = s->n;
  /* y, stage and four stages (12 x n); eleven 6 x n buffers; mq; two drive blocks; dk; e_prev */
  const long doubles = n * (12 * 6 + 6 * 11 + 12 + 28 * 2 + s->dk_outputs + 1);
  double* memory = (double*)calloc((size_t)doubles, sizeof(double));
  if (!memory) return 2;
  double* cursor = memory;
  ss_work w;
  w.n = n;
  w.y = take(&cursor, 12 * n);
  w.stage = take(&cursor, 12 * n);
  for (int r = 0; r < 4; ++r) w.k[r] = take(&cursor, 12 * n);
  w.target = take(&cursor, 6 * n);
  w.torque = take(&cursor, 6 * n);
  w.limit = take(&cursor, 6 * n);
  w.speed = take(&cursor, 6 * n);
  w.held = take(&cursor, 6 * n);
  w.pending = take(&cursor, 6 * n);
  w.lag = take(&cursor, 6 * n);
  w.u = take(&cursor, 6 * n);
  w.model_t = take(&cursor, 6 * n);
  w.computed = take(&cursor, 6 * n);
  w.s_prev = take(&cursor, 6 * n);
  w.mq = take(&cursor, 12 * n);
  w.pdrive = take(&cursor, 28 * n);
  w.mdrive = take(&cursor, 28 * n);
  w.dk = take(&cursor, s->dk_outputs * n);
  w.e_prev = take(&cursor, n);
  memcpy(w.pdrive, s->plant_drive, sizeof(double) * 28 * n);
  memcpy(w.mdrive, s->model_drive, sizeof(double) * 28 * n);
  memcpy(w.y, s->q0, sizeof(double) * 6 * n);
  memcpy(w.y + 6 * n, s->qd0, sizeof(double) * 6 * n);
  w.any_model = 0;
  for (long i = 0; i < n; ++i) {
    w.any_model |= s->controller[i] == SS_COMPUTED_TORQUE || s->controller[i] == SS_PD_FF;
    s->failed_tick[i] = -1;
    s->tcp_error_peak_m[i] = 0.0;
    s->tcp_error_square_integral[i] = 0.0;
  }
  for (long e = 0; e < 6 * n; ++e) s->saturated_s[e] = s->torque_peak_nm[e] = 0.0;
  s->evaluations = 0;
  int status = 0;
  for (long k = 0; k <= s->ticks && !status; ++k) {
    if (s->discrete) {
      /* The sample at t_k gives the command u_k; the one in force over period k is u_(k-delay)
       * (u_-1 = u_0: the loop was holding the start before the task began). */
      if (control(s, &w, w.y, 2 * k * s->substeps, w.computed)) {
        status = 1;
        break;
      }
      if (k == 0) {
        memcpy(w.pending, w.computed, sizeof(double) * 6 * n);
        memcpy(w.lag, w.computed, sizeof(double) * 6 * n);
      }
      memcpy(w.held, s->delay ? w.pending : w.computed, sizeof(double) * 6 * n);
      memcpy(w.pending, w.computed, sizeof(double) * 6 * n);
    }
    if (at_tick(s, &w, k)) {
      status = 1;
      break;
    }
    if (k == s->ticks) break;
    const double period = s->tick_s[k + 1] - s->tick_s[k];
    const double h = period / (double)s->substeps;
    for (long sub = 0; sub < s->substeps && !status; ++sub) status = step(s, &w, k, sub, h, sub * h);
    if (s->discrete) {
      lagged(s, &w, period); /* the current loop's output at the next tick */
      memcpy(w.lag, w.target, sizeof(double) * 6 * n);
    }
    s->evaluations += 4 * s->substeps;
  }
  free(memory);
  return status;
}

/* The benchmark's floor: ns per call of a kernel on n samples (inputs as the engine lays them out),
 * the best of `repeats` timings of `calls` calls each, timed here so that no caller's overhead counts. */
SS_EXPORT double ss_kernel_ns(ss_batch_fn f, const double* const* in, long blocks, long n, long calls, long repeats,
                              double* out) {
  long ss[8], es[8];
  for (long b = 0; b < blocks && b < 8; ++b) ss[b] = 1, es[b] = n;
  double best = 1e300;
  for (long r = 0; r < repeats; ++r) {
    struct timespec a, z;
    clock_gettime(CLOCK_MONOTONIC, &a);
    for (long c = 0; c < calls; ++c) f(in, ss, es, out, 1, n, n);
    clock_gettime(CLOCK_MONOTONIC, &z);
    const double ns = ((double)(z.tv_sec - a.tv_sec) * 1e9 + (double)(z.tv_nsec - a.tv_nsec)) / (double)calls;
    if (ns < best) best = ns;
  }
  return best;
}
