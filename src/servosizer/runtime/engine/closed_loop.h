/* The closed-loop simulation engine's data: what the caller passes (ss_simulation, mirrored field
 * for field by servosizer.runtime.closed_loop.SimulationInputs) and the engine's own work arrays. */

#ifndef SERVOSIZER_CLOSED_LOOP_H
#define SERVOSIZER_CLOSED_LOOP_H

#define SS_EXPORT __attribute__((visibility("default")))

typedef int (*ss_batch_fn)(const double* const* in, const long* in_sample_stride, const long* in_elem_stride,
                           double* out, long out_sample_stride, long out_elem_stride, long n);

enum { SS_PD = 0, SS_PD_FF = 1, SS_COMPUTED_TORQUE = 2, SS_UNPOWERED = 3 };

/* Mirrored field for field by servosizer.runtime.closed_loop.SimulationInputs (ctypes). */
typedef struct {
  ss_batch_fn forward_dynamics;  /* (q, qd, torque, drive, friction) -> qdd */
  ss_batch_fn motor_torques;     /* (q, qd, qdd, drive, friction) -> the six motor torques */
  ss_batch_fn direct_kinematics; /* q -> ..., the TCP position among its outputs */
  long dk_outputs;               /* outputs of direct_kinematics */
  long dk_tcp[3];                /* the indices of tcp_x, tcp_y, tcp_z among them */
  long model_blocks;             /* parametric code: its model blocks (points, mass, branches), else 0 */
  const double* model_block[4];  /* each one row shared by every simulation, appended to every call */
  long n;                        /* simulations */
  long ticks;                    /* control periods */
  long substeps;                 /* RK4 steps per period */
  int discrete;                  /* 1: the controller at the ticks, held; 0: at every stage */
  int delay;                     /* discrete: periods between a sample and its command (0 or 1) */
  const double* tick_s;          /* ticks + 1 times (s) */
  const double* q_ref;           /* stage grid x 6, row-major */
  const double* qd_ref;
  const double* qdd_ref;
  const double* payload_ref_kg;  /* stage grid: the task's payload */
  const double* tcp_ref_m;       /* (ticks + 1) x 3: the reference's TCP position at the ticks */
  const int* controller;         /* n: SS_PD, SS_PD_FF, SS_COMPUTED_TORQUE or SS_UNPOWERED */
  const double* kp;              /* 6 x n: N m/rad on motor angles (PD), 1/s^2 (computed torque) */
  const double* kd;              /* 6 x n: N m s/rad (PD), 1/s (computed torque) */
  const double* motor_from_actuator; /* 36 x n: row-major 6 x 6 per simulation */
  const double* plant_drive;     /* 28 x n: the plant's drive block */
  const double* plant_payload_kg;/* n: the plant's payload, NaN for the task's */
  const double* plant_friction;  /* 2 x n */
  const double* model_drive;     /* 28 x n: the controller's model (its payload: the task's) */
  const double* model_friction;  /* 2 x n */
  const double* current_lag_s;   /* n: the current loop's time constant, 0 for none */
  long curve_points;             /* points per peak curve */
  const double* curve_speed_rad_s; /* 6 x curve_points x n, increasing along the points */
  const double* curve_torque_nm;   /* 6 x curve_points x n */
  const double* curve_slope;       /* 6 x curve_points x n: N m per rad/s of the segment from each
                                      point (0 for the last and for repeated points) */
  const int* saturate;           /* n: 0 applies the command unclipped */
  const double* q0;              /* 6 x n */
  const double* qd0;             /* 6 x n */
  /* outputs */
  double* history;               /* NULL, or (ticks + 1) x 6 fields x 6 x n, fields: q, qd, command,
                                    torque, limit, motor speed */
  double* tcp_error_peak_m;      /* n */
  double* tcp_error_square_integral; /* n: trapezoid of |e|^2 over the ticks (m^2 s) */
  double* saturated_s;           /* 6 x n: trapezoid of |target| > limit over the ticks */
  double* torque_peak_nm;        /* 6 x n: the largest |torque| at the ticks */
  long* failed_tick;             /* n: -1, or the period in which the state left the workspace */
  long evaluations;              /* out: forward-dynamics evaluations per simulation */
} ss_simulation;

typedef struct {
  long n;
  double* y;       /* 12 x n: q then qd */
  double* stage;   /* 12 x n: a stage's state */
  double* k[4];    /* 12 x n: the stages' derivatives */
  double* target;  /* 6 x n: the torque asked of the motors (command or lag output) */
  double* torque;  /* 6 x n: after the clip */
  double* limit;   /* 6 x n */
  double* speed;   /* 6 x n: motor speeds */
  double* held;    /* 6 x n: the discrete command in force */
  double* pending; /* 6 x n: the command computed at the last tick (delay 1) */
  double* lag;     /* 6 x n: the current loop's output at the last tick */
  double* u;       /* 6 x n: the model-torque call's acceleration (computed torque) */
  double* mq;      /* 12 x n: the model-torque call's q, qd */
  double* model_t; /* 6 x n: its output */
  double* computed;/* 6 x n: the discrete controller's command at this tick */
  double* pdrive;  /* 28 x n */
  double* mdrive;  /* 28 x n */
  double* dk;      /* dk_outputs x n */
  double* e_prev;  /* n: |e|^2 at the last tick */
  double* s_prev;  /* 6 x n: saturated at the last tick */
  int any_model;   /* some simulation calls the model torques */
} ss_work;

#endif
