/*
 * The paper's 50 s scenario with the HOSMDO controller from the C library and a small
 * quadrotor attitude plant written here: ZYX Euler kinematics, a rigid body with diagonal
 * inertia and the disturbance d_tau = (0.05, -0.05, 0.05) N m, and per axis a first-order
 * actuator with transport delay (T_a tau' = -tau + u(t - t_d), T_a = 0.1 s, t_d = 40 ms),
 * integrated by RK4 at the 1 ms control step. Prints Table 2: the RMS of the attitude
 * tracking errors over 40-50 s, in degrees, for each observer discretization.
 *
 * The loop is the Gauss-Seidel order of the co-simulation: at t_k read the plant and the
 * reference, compute u(t_k), then integrate the plant over [t_k, t_k + dt].
 *
 * Build (after `cargo xtask dist`):
 *   gcc -std=c99 -Wall -Wextra -Werror -pedantic -I target/include \
 *       hosmdo-capi/c/paper_scenario.c target/release/libhosmdo_capi.a -lm -lpthread -ldl
 * Usage: paper_scenario [implicit|taylor|euler]   (all three when no argument is given)
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hosmdo_capi.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)
#define STEP_NS 1000000LL       /* the control step, 1 ms, in nanoseconds */
#define STEPS 50000             /* 50 s */
#define DELAY_STEPS 40          /* t_d = 40 ms = 40 control steps */

/* The plant: x = phi, theta, psi (rad), wx, wy, wz (rad/s), tau_x, tau_y, tau_z (N m). */
typedef struct {
    double inertia[3];   /* kg m^2 */
    double t_a;          /* actuator time constant, s */
    double d_tau[3];     /* external disturbance torque, N m */
} plant_t;

static void plant_rhs(const plant_t *p, const double x[9], const double u_delayed[3],
                      double dx[9])
{
    const double phi = x[0], theta = x[1];
    const double wx = x[3], wy = x[4], wz = x[5];
    const double sp = sin(phi), cp = cos(phi), ct = cos(theta), tt = tan(theta);
    const double *j = p->inertia;
    int i;
    dx[0] = wx + (wy * sp + wz * cp) * tt;
    dx[1] = wy * cp - wz * sp;
    dx[2] = (wy * sp + wz * cp) / ct;
    /* J w' = -w x (J w) + tau + d_tau */
    dx[3] = ((j[1] - j[2]) * wy * wz + x[6] + p->d_tau[0]) / j[0];
    dx[4] = ((j[2] - j[0]) * wz * wx + x[7] + p->d_tau[1]) / j[1];
    dx[5] = ((j[0] - j[1]) * wx * wy + x[8] + p->d_tau[2]) / j[2];
    for (i = 0; i < 3; i++) {
        dx[6 + i] = (-x[6 + i] + u_delayed[i]) / p->t_a;
    }
}

/* One RK4 step of h seconds; the delayed command is constant over the step, since t_d is a
 * whole number of steps and the commands are held. */
static void plant_step(const plant_t *p, double x[9], const double u_delayed[3], double h)
{
    double k1[9], k2[9], k3[9], k4[9], y[9];
    int i;
    plant_rhs(p, x, u_delayed, k1);
    for (i = 0; i < 9; i++) y[i] = x[i] + 0.5 * h * k1[i];
    plant_rhs(p, y, u_delayed, k2);
    for (i = 0; i < 9; i++) y[i] = x[i] + 0.5 * h * k2[i];
    plant_rhs(p, y, u_delayed, k3);
    for (i = 0; i < 9; i++) y[i] = x[i] + h * k3[i];
    plant_rhs(p, y, u_delayed, k4);
    for (i = 0; i < 9; i++) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

static void sine(double a, double w, double t, hosmdo_reference_t *r)
{
    r->angle = a * sin(w * t);
    r->d1 = a * w * cos(w * t);
    r->d2 = -a * w * w * sin(w * t);
    r->d3 = -a * w * w * w * cos(w * t);
}

/* The paper's reference: phi 0; theta 30 deg sin(2 pi t / 10); psi 0, a 5 deg step at 16 s,
 * then 10 deg sin(2 pi t / 8) from 32 s. */
static void reference(double t, hosmdo_reference_t r[3])
{
    memset(r, 0, 3 * sizeof r[0]);
    sine(30.0 * DEG, 2.0 * PI / 10.0, t, &r[1]);
    if (t >= 32.0) {
        sine(10.0 * DEG, 2.0 * PI / 8.0, t, &r[2]);
    } else if (t >= 16.0) {
        r[2].angle = 5.0 * DEG;
    }
}

/* Caller-owned state, statically allocated: no heap anywhere. */
static union {
    unsigned char bytes[HOSMDO_STATE_SIZE];
    double align_double;
    uint64_t align_u64;
} state_storage;

static int check(hosmdo_status_t s, const char *what)
{
    if (s != HOSMDO_OK) {
        fprintf(stderr, "%s: %s (%d)\n", what, hosmdo_status_message(s), (int)s);
        return 1;
    }
    return 0;
}

/* Runs the scenario; writes the RMS over 40-50 s (deg) per channel. */
static int run(hosmdo_discretization_t discretization, double rms[3])
{
    hosmdo_state_t *state = (hosmdo_state_t *)state_storage.bytes;
    hosmdo_params_t params;
    hosmdo_inputs_t in;
    hosmdo_outputs_t out;
    const plant_t plant = {{0.1025, 0.0859, 0.115}, 0.1, {0.05, -0.05, 0.05}};
    double x[9] = {0};
    double commands[DELAY_STEPS][3];  /* u(t_k) for the last t_d: the actuator's delay */
    double sum[3] = {0};
    const double dt = (double)STEP_NS / 1e9;
    long k, n = 0;
    int i;

    if (hosmdo_state_size() > sizeof state_storage.bytes ||
        hosmdo_state_align() > HOSMDO_STATE_ALIGN) {
        fprintf(stderr, "state storage too small for this library\n");
        return 1;
    }
    if (check(hosmdo_params_default(&params), "hosmdo_params_default")) return 1;
    params.discretization = discretization;
    if (check(hosmdo_init(state, sizeof state_storage.bytes, &params, NULL, 0), "hosmdo_init"))
        return 1;
    memset(commands, 0, sizeof commands);  /* the actuator at rest before the start */

    for (k = 0; k <= STEPS; k++) {
        /* t_k exactly as the library's (and the FMUs') nanosecond clock has it */
        const double t = (double)(k * STEP_NS) / 1e9;
        double *slot = commands[k % DELAY_STEPS];
        double u_delayed[3];
        for (i = 0; i < 3; i++) {
            in.attitude[i] = x[i];
            in.body_rates[i] = x[3 + i];
            in.torque[i] = x[6 + i];
        }
        reference(t, in.reference);
        if (t >= 40.0 - 1e-9) {
            for (i = 0; i < 3; i++) {
                const double e = (in.reference[i].angle - x[i]) / DEG;
                sum[i] += e * e;
            }
            n++;
        }
        if (k == STEPS) break;
        if (check(hosmdo_step(state, &in, dt, &out), "hosmdo_step")) return 1;
        /* the slot holds u(t_k - t_d), which acts now; u(t_k) replaces it */
        memcpy(u_delayed, slot, sizeof u_delayed);
        memcpy(slot, out.u, sizeof out.u);
        plant_step(&plant, x, u_delayed, dt);
    }
    for (i = 0; i < 3; i++) rms[i] = sqrt(sum[i] / (double)n);
    return check(hosmdo_deinit(state), "hosmdo_deinit");
}

int main(int argc, char **argv)
{
    static const char *names[3] = {"implicit", "taylor", "euler"};
    static const hosmdo_discretization_t schemes[3] = {
        HOSMDO_DISCRETIZATION_IMPLICIT, HOSMDO_DISCRETIZATION_TAYLOR,
        HOSMDO_DISCRETIZATION_EULER};
    int s, chosen = -1;
    if (argc > 2) {
        fprintf(stderr, "usage: %s [implicit|taylor|euler]\n", argv[0]);
        return 2;
    }
    if (argc == 2) {
        for (s = 0; s < 3; s++) {
            if (strcmp(argv[1], names[s]) == 0) chosen = s;
        }
        if (chosen < 0) {
            fprintf(stderr, "unknown discretization %s\n", argv[1]);
            return 2;
        }
    }
    printf("hosmdo-capi %s: the paper's scenario at 1 ms, C plant (RK4)\n", hosmdo_version());
    printf("Table 2: RMS of the attitude tracking errors over 40-50 s (deg)\n");
    printf("%-22s %12s %12s %12s\n", "", "roll", "pitch", "yaw");
    printf("%-22s %12.4g %12.4g %12.4g\n", "paper (proposed)", 0.0024, 0.0010, 0.0015);
    for (s = 0; s < 3; s++) {
        double rms[3];
        if (chosen >= 0 && s != chosen) continue;
        if (run(schemes[s], rms)) return 1;
        printf("proposed, %-12s %12.4g %12.4g %12.4g\n", names[s], rms[0], rms[1], rms[2]);
    }
    return 0;
}
