/*
 * The C API's bad-call tests, in C: every pointer NULL, buffers too small, misaligned and
 * overlapping, uninitialized and deinitialized states, non-finite inputs, bad steps, calls out
 * of order, a full delay line, corrupted saved state. Each refused call must return its
 * documented code and leave the state (and the outputs) byte for byte as they were.
 * Also: evaluate + commit + advance is step, and save / restore continues bit for bit.
 *
 * Prints one line per failed check and closes with "N passed, M failed"; exit status 1 on
 * any failure.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hosmdo_capi.h"

static int passed, failed;

#define CHECK(cond)                                                              \
    do {                                                                         \
        if (cond) {                                                              \
            passed++;                                                            \
        } else {                                                                 \
            failed++;                                                            \
            printf("FAIL %s:%d: %s\n", __FILE__, __LINE__, #cond);               \
        }                                                                        \
    } while (0)

#define EXPECT(call, status)                                                     \
    do {                                                                         \
        hosmdo_status_t got_ = (call);                                           \
        if (got_ == (status)) {                                                  \
            passed++;                                                            \
        } else {                                                                 \
            failed++;                                                            \
            printf("FAIL %s:%d: %s returned %d (%s), expected %s\n", __FILE__,   \
                   __LINE__, #call, (int)got_, hosmdo_status_message(got_),      \
                   #status);                                                     \
        }                                                                        \
    } while (0)

/* 8-aligned storage; one extra entry so that a deliberately misaligned pointer fits. */
typedef union {
    unsigned char bytes[HOSMDO_STATE_SIZE + 16];
    double align_double;
    uint64_t align_u64;
} storage_t;

static storage_t s1, s2, s3;
static double delay1[64 * 4], delay2[64 * 4];
static unsigned char saved[1 << 16], saved_copy[1 << 16];

#define STATE(s) ((hosmdo_state_t *)(s).bytes)

static void inputs_at(long k, hosmdo_inputs_t *in)
{
    const double t = (double)k * 1e-3;
    int i;
    memset(in, 0, sizeof *in);
    for (i = 0; i < 3; i++) {
        in->attitude[i] = 0.1 * (i + 1) * sin(3.0 * t);
        in->body_rates[i] = 0.3 * cos(3.0 * t + i);
        in->torque[i] = 0.01 * sin(t + i);
        in->reference[i].angle = 0.5 * sin(0.6 * t);
        in->reference[i].d1 = 0.3 * cos(0.6 * t);
        in->reference[i].d2 = -0.18 * sin(0.6 * t);
        in->reference[i].d3 = -0.108 * cos(0.6 * t);
    }
}

static void test_static_queries(void)
{
    hosmdo_status_t s;
    CHECK(hosmdo_version() != NULL && strlen(hosmdo_version()) > 0);
    CHECK(hosmdo_version_number() ==
          HOSMDO_VERSION_MAJOR * 10000u + HOSMDO_VERSION_MINOR * 100u + HOSMDO_VERSION_PATCH);
    for (s = HOSMDO_OK; s <= HOSMDO_ERR_INTERNAL; s++) {
        CHECK(hosmdo_status_message(s) != NULL);
        CHECK(strcmp(hosmdo_status_message(s), "unknown status") != 0);
    }
    CHECK(strcmp(hosmdo_status_message(-1), "unknown status") == 0);
    CHECK(strcmp(hosmdo_status_message(1000), "unknown status") == 0);
    CHECK(hosmdo_state_size() == HOSMDO_STATE_SIZE);
    CHECK(hosmdo_state_align() == HOSMDO_STATE_ALIGN);
    CHECK(hosmdo_delay_buffer_align() == HOSMDO_DELAY_BUFFER_ALIGN);
}

static void test_params(void)
{
    hosmdo_params_t p;
    const char *field = "not touched";
    size_t size = 7;
    uint32_t cap = 0;
    EXPECT(hosmdo_params_default(NULL), HOSMDO_ERR_NULL_POINTER);
    EXPECT(hosmdo_params_default(&p), HOSMDO_OK);
    CHECK(p.inertia[1] == 0.0859 && p.actuator_time_constant == 0.1);
    CHECK(p.axes[2].hosmdo1_beta[0] == 10.0 && p.delay_capacity == 40001);
    EXPECT(hosmdo_params_validate(NULL, &field), HOSMDO_ERR_NULL_POINTER);
    EXPECT(hosmdo_params_validate(&p, &field), HOSMDO_OK);
    CHECK(field == NULL);
    EXPECT(hosmdo_params_validate(&p, NULL), HOSMDO_OK);

    p.axes[1].hosmdo2_beta[0] = -1.0;
    EXPECT(hosmdo_params_validate(&p, &field), HOSMDO_ERR_INVALID_PARAMETER);
    CHECK(field != NULL && strcmp(field, "axes[1].hosmdo2_beta[0]") == 0);
    EXPECT(hosmdo_params_validate(&p, NULL), HOSMDO_ERR_INVALID_PARAMETER);
    hosmdo_params_default(&p);
    p.axes[0].k3 = -10.0; /* k3 > -1/T_a = -10 fails at the bound */
    EXPECT(hosmdo_params_validate(&p, &field), HOSMDO_ERR_INVALID_PARAMETER);
    CHECK(field != NULL && strcmp(field, "axes[0].k3") == 0);
    hosmdo_params_default(&p);
    p.actuator_time_constant = NAN;
    EXPECT(hosmdo_params_validate(&p, &field), HOSMDO_ERR_INVALID_PARAMETER);
    CHECK(field != NULL && strcmp(field, "actuator_time_constant") == 0);
    hosmdo_params_default(&p);
    p.discretization = 3;
    EXPECT(hosmdo_params_validate(&p, &field), HOSMDO_ERR_INVALID_PARAMETER);
    CHECK(field != NULL && strcmp(field, "discretization") == 0);
    hosmdo_params_default(&p);
    p.delay_capacity = 0;
    EXPECT(hosmdo_params_validate(&p, &field), HOSMDO_ERR_INVALID_PARAMETER);
    CHECK(field != NULL && strcmp(field, "delay_capacity") == 0);

    hosmdo_params_default(&p);
    EXPECT(hosmdo_delay_buffer_size(NULL, &size), HOSMDO_ERR_NULL_POINTER);
    EXPECT(hosmdo_delay_buffer_size(&p, NULL), HOSMDO_ERR_NULL_POINTER);
    EXPECT(hosmdo_delay_buffer_size(&p, &size), HOSMDO_OK);
    CHECK(size == 0);
    p.torque_source = HOSMDO_TORQUE_VIRTUAL_SENSOR;
    p.delay_capacity = 41;
    EXPECT(hosmdo_delay_buffer_size(&p, &size), HOSMDO_OK);
    CHECK(size == 41 * HOSMDO_DELAY_ENTRY_SIZE);
    p.inertia[0] = 0.0;
    size = 7;
    EXPECT(hosmdo_delay_buffer_size(&p, &size), HOSMDO_ERR_INVALID_PARAMETER);
    CHECK(size == 7);

    EXPECT(hosmdo_required_delay_capacity(0.04, 1e-3, &cap), HOSMDO_OK);
    CHECK(cap == 41);
    EXPECT(hosmdo_required_delay_capacity(0.04, 1e-6, &cap), HOSMDO_OK);
    CHECK(cap == 40001);
    EXPECT(hosmdo_required_delay_capacity(0.04, 1e-3, NULL), HOSMDO_ERR_NULL_POINTER);
    EXPECT(hosmdo_required_delay_capacity(-1.0, 1e-3, &cap), HOSMDO_ERR_INVALID_PARAMETER);
    EXPECT(hosmdo_required_delay_capacity(0.04, 0.0, &cap), HOSMDO_ERR_INVALID_STEP);
    EXPECT(hosmdo_required_delay_capacity(0.04, NAN, &cap), HOSMDO_ERR_INVALID_STEP);
    EXPECT(hosmdo_required_delay_capacity(1e9, 1e-9, &cap), HOSMDO_ERR_BUFFER_TOO_SMALL);
}

static void test_init(void)
{
    hosmdo_params_t p;
    hosmdo_params_default(&p);
    memset(&s1, 0, sizeof s1);
    EXPECT(hosmdo_init(NULL, HOSMDO_STATE_SIZE, &p, NULL, 0), HOSMDO_ERR_NULL_POINTER);
    EXPECT(hosmdo_init(STATE(s1), HOSMDO_STATE_SIZE - 1, &p, NULL, 0),
           HOSMDO_ERR_BUFFER_TOO_SMALL);
    EXPECT(hosmdo_init((hosmdo_state_t *)(s1.bytes + 4), HOSMDO_STATE_SIZE, &p, NULL, 0),
           HOSMDO_ERR_MISALIGNED);
    EXPECT(hosmdo_init(STATE(s1), HOSMDO_STATE_SIZE, NULL, NULL, 0), HOSMDO_ERR_NULL_POINTER);
    p.inertia[2] = -1.0;
    EXPECT(hosmdo_init(STATE(s1), HOSMDO_STATE_SIZE, &p, NULL, 0),
           HOSMDO_ERR_INVALID_PARAMETER);
    hosmdo_params_default(&p);
    p.torque_source = HOSMDO_TORQUE_VIRTUAL_SENSOR;
    p.delay_capacity = 41;
    EXPECT(hosmdo_init(STATE(s1), HOSMDO_STATE_SIZE, &p, NULL, 0), HOSMDO_ERR_NULL_POINTER);
    EXPECT(hosmdo_init(STATE(s1), HOSMDO_STATE_SIZE, &p, delay1, 41 * 32 - 1),
           HOSMDO_ERR_BUFFER_TOO_SMALL);
    EXPECT(hosmdo_init(STATE(s1), HOSMDO_STATE_SIZE, &p, (unsigned char *)delay1 + 4,
                       41 * 32),
           HOSMDO_ERR_MISALIGNED);
    /* the delay buffer inside the state buffer */
    EXPECT(hosmdo_init(STATE(s1), HOSMDO_STATE_SIZE, &p, s1.bytes + 8, 41 * 32),
           HOSMDO_ERR_DELAY_BUFFER);
    {
        /* nothing refused above wrote the buffer */
        static const storage_t zero;
        CHECK(memcmp(&s1, &zero, sizeof s1) == 0);
    }
    EXPECT(hosmdo_init(STATE(s1), HOSMDO_STATE_SIZE, &p, delay1, sizeof delay1), HOSMDO_OK);
    EXPECT(hosmdo_deinit(STATE(s1)), HOSMDO_OK);
}

static void test_uninitialized(void)
{
    hosmdo_inputs_t in;
    hosmdo_outputs_t out;
    double t;
    size_t n;
    hosmdo_params_t p;
    inputs_at(0, &in);
    memset(&s2, 0, sizeof s2);
    EXPECT(hosmdo_step(STATE(s2), &in, 1e-3, &out), HOSMDO_ERR_NOT_INITIALIZED);
    EXPECT(hosmdo_evaluate(STATE(s2), &in, &out), HOSMDO_ERR_NOT_INITIALIZED);
    EXPECT(hosmdo_commit(STATE(s2)), HOSMDO_ERR_NOT_INITIALIZED);
    EXPECT(hosmdo_advance(STATE(s2), 1e-3), HOSMDO_ERR_NOT_INITIALIZED);
    EXPECT(hosmdo_reset(STATE(s2)), HOSMDO_ERR_NOT_INITIALIZED);
    EXPECT(hosmdo_deinit(STATE(s2)), HOSMDO_ERR_NOT_INITIALIZED);
    EXPECT(hosmdo_time(STATE(s2), &t), HOSMDO_ERR_NOT_INITIALIZED);
    EXPECT(hosmdo_last_outputs(STATE(s2), &out), HOSMDO_ERR_NOT_INITIALIZED);
    EXPECT(hosmdo_get_params(STATE(s2), &p), HOSMDO_ERR_NOT_INITIALIZED);
    EXPECT(hosmdo_saved_size(STATE(s2), &n), HOSMDO_ERR_NOT_INITIALIZED);
    EXPECT(hosmdo_save(STATE(s2), saved, sizeof saved, &n), HOSMDO_ERR_NOT_INITIALIZED);
    memset(&s2, 0xA5, sizeof s2); /* garbage is not a state either */
    EXPECT(hosmdo_step(STATE(s2), &in, 1e-3, &out), HOSMDO_ERR_NOT_INITIALIZED);
    EXPECT(hosmdo_step(NULL, &in, 1e-3, &out), HOSMDO_ERR_NULL_POINTER);
    EXPECT(hosmdo_step((hosmdo_state_t *)(s2.bytes + 1), &in, 1e-3, &out),
           HOSMDO_ERR_MISALIGNED);
    EXPECT(hosmdo_time(NULL, &t), HOSMDO_ERR_NULL_POINTER);
}

/* The state and the outputs, to check that a refused call changed neither. */
static storage_t snapshot;
static hosmdo_outputs_t out_snapshot;

static void take_snapshot(const hosmdo_outputs_t *out)
{
    memcpy(&snapshot, &s1, sizeof s1);
    memcpy(&out_snapshot, out, sizeof *out);
}

static int unchanged(const hosmdo_outputs_t *out)
{
    return memcmp(&snapshot, &s1, sizeof s1) == 0 &&
           memcmp(&out_snapshot, out, sizeof *out) == 0;
}

static void test_step_refusals(void)
{
    hosmdo_params_t p;
    hosmdo_inputs_t in;
    hosmdo_outputs_t out;
    double *field = (double *)&in;
    const size_t n_fields = sizeof in / sizeof(double);
    size_t i;
    long k;
    hosmdo_params_default(&p);
    EXPECT(hosmdo_init(STATE(s1), HOSMDO_STATE_SIZE, &p, NULL, 0), HOSMDO_OK);
    for (k = 0; k < 100; k++) {
        inputs_at(k, &in);
        EXPECT(hosmdo_step(STATE(s1), &in, 1e-3, &out), HOSMDO_OK);
    }
    inputs_at(k, &in);
    take_snapshot(&out);
    EXPECT(hosmdo_step(STATE(s1), NULL, 1e-3, &out), HOSMDO_ERR_NULL_POINTER);
    EXPECT(hosmdo_step(STATE(s1), &in, 1e-3, NULL), HOSMDO_ERR_NULL_POINTER);
    EXPECT(hosmdo_step(STATE(s1), (const hosmdo_inputs_t *)((const char *)&in + 1), 1e-3,
                       &out),
           HOSMDO_ERR_MISALIGNED);
    EXPECT(hosmdo_step(STATE(s1), &in, 0.0, &out), HOSMDO_ERR_INVALID_STEP);
    EXPECT(hosmdo_step(STATE(s1), &in, -1e-3, &out), HOSMDO_ERR_INVALID_STEP);
    EXPECT(hosmdo_step(STATE(s1), &in, NAN, &out), HOSMDO_ERR_INVALID_STEP);
    EXPECT(hosmdo_step(STATE(s1), &in, INFINITY, &out), HOSMDO_ERR_INVALID_STEP);
    EXPECT(hosmdo_step(STATE(s1), &in, 4e-10, &out), HOSMDO_ERR_INVALID_STEP);
    EXPECT(hosmdo_step(STATE(s1), &in, 3e9, &out), HOSMDO_ERR_TIME_RANGE);
    EXPECT(hosmdo_advance(STATE(s1), 0.0), HOSMDO_ERR_INVALID_STEP);
    EXPECT(hosmdo_commit(STATE(s1)), HOSMDO_ERR_SEQUENCE);
    for (i = 0; i < n_fields; i++) {
        const double keep = field[i];
        field[i] = (i % 2) ? NAN : -INFINITY;
        EXPECT(hosmdo_step(STATE(s1), &in, 1e-3, &out), HOSMDO_ERR_NON_FINITE_INPUT);
        EXPECT(hosmdo_evaluate(STATE(s1), &in, &out), HOSMDO_ERR_NON_FINITE_INPUT);
        field[i] = keep;
    }
    CHECK(unchanged(&out));
    /* the run goes on as if nothing had been refused */
    EXPECT(hosmdo_step(STATE(s1), &in, 1e-3, &out), HOSMDO_OK);
    CHECK(out.time == 0.1);
    CHECK(isfinite(out.u[0]) && isfinite(out.axes[2].f2_hat));
}

static void test_split_is_step(void)
{
    hosmdo_params_t p;
    hosmdo_inputs_t in, other;
    hosmdo_outputs_t a, b, c;
    double t = -1.0;
    long k;
    int same = 1;
    hosmdo_params_default(&p);
    p.discretization = HOSMDO_DISCRETIZATION_EULER;
    p.start_time = 2.5;
    EXPECT(hosmdo_init(STATE(s1), HOSMDO_STATE_SIZE, &p, NULL, 0), HOSMDO_OK);
    EXPECT(hosmdo_init(STATE(s2), HOSMDO_STATE_SIZE, &p, NULL, 0), HOSMDO_OK);
    EXPECT(hosmdo_commit(STATE(s2)), HOSMDO_ERR_SEQUENCE);
    for (k = 0; k < 300; k++) {
        inputs_at(k, &in);
        inputs_at(k + 13, &other);
        if (hosmdo_step(STATE(s1), &in, 1e-3, &a) != HOSMDO_OK) same = 0;
        /* evaluate as often as wanted; the last evaluation is committed */
        if (hosmdo_evaluate(STATE(s2), &other, &c) != HOSMDO_OK) same = 0;
        if (hosmdo_evaluate(STATE(s2), &in, &b) != HOSMDO_OK) same = 0;
        if (hosmdo_commit(STATE(s2)) != HOSMDO_OK) same = 0;
        if (k == 0) {
            EXPECT(hosmdo_commit(STATE(s2)), HOSMDO_ERR_SEQUENCE);
            EXPECT(hosmdo_evaluate(STATE(s2), &in, &c), HOSMDO_ERR_SEQUENCE);
            EXPECT(hosmdo_step(STATE(s2), &in, 1e-3, &c), HOSMDO_ERR_SEQUENCE);
        }
        if (hosmdo_advance(STATE(s2), 1e-3) != HOSMDO_OK) same = 0;
        if (memcmp(&a, &b, sizeof a) != 0) same = 0;
    }
    CHECK(same);
    EXPECT(hosmdo_time(STATE(s1), &t), HOSMDO_OK);
    CHECK(t == 2.8);
    EXPECT(hosmdo_last_outputs(STATE(s2), &c), HOSMDO_OK);
    CHECK(memcmp(&c, &b, sizeof c) == 0);
    EXPECT(hosmdo_last_outputs(STATE(s2), NULL), HOSMDO_ERR_NULL_POINTER);
    {
        hosmdo_params_t q;
        EXPECT(hosmdo_get_params(STATE(s2), &q), HOSMDO_OK);
        CHECK(memcmp(&p, &q, sizeof p) == 0);
    }
    EXPECT(hosmdo_reset(STATE(s1)), HOSMDO_OK);
    EXPECT(hosmdo_time(STATE(s1), &t), HOSMDO_OK);
    CHECK(t == 2.5);
    EXPECT(hosmdo_last_outputs(STATE(s1), &c), HOSMDO_OK);
    CHECK(c.u[0] == 0.0 && c.u[1] == 0.0 && c.u[2] == 0.0);
}

static void test_delay_line_full(void)
{
    hosmdo_params_t p;
    hosmdo_inputs_t in;
    hosmdo_outputs_t out;
    long k;
    hosmdo_status_t s = HOSMDO_OK;
    hosmdo_params_default(&p);
    p.torque_source = HOSMDO_TORQUE_VIRTUAL_SENSOR;
    p.delay_capacity = 20; /* 40 ms at 1 ms needs 41 */
    EXPECT(hosmdo_init(STATE(s1), HOSMDO_STATE_SIZE, &p, delay1, 20 * 32), HOSMDO_OK);
    for (k = 0; k < 100 && s == HOSMDO_OK; k++) {
        inputs_at(k, &in);
        take_snapshot(&out);
        s = hosmdo_step(STATE(s1), &in, 1e-3, &out);
    }
    EXPECT(s, HOSMDO_ERR_DELAY_LINE_FULL);
    CHECK(k == 21);
    CHECK(unchanged(&out));
    /* larger steps fit: 40 ms / 2.5 ms = 16 pending commands */
    EXPECT(hosmdo_step(STATE(s1), &in, 2.5e-3, &out), HOSMDO_ERR_DELAY_LINE_FULL);
    EXPECT(hosmdo_reset(STATE(s1)), HOSMDO_OK);
    for (k = 0; k < 100; k++) {
        inputs_at(k, &in);
        EXPECT(hosmdo_step(STATE(s1), &in, 2.5e-3, &out), HOSMDO_OK);
    }
}

static void test_saved_state(void)
{
    hosmdo_params_t p;
    hosmdo_inputs_t in;
    hosmdo_outputs_t a, b;
    size_t size = 0, written = 0;
    long k;
    int same = 1;
    hosmdo_params_default(&p);
    p.torque_source = HOSMDO_TORQUE_VIRTUAL_SENSOR;
    p.delay_capacity = 41;
    p.discretization = HOSMDO_DISCRETIZATION_TAYLOR;
    EXPECT(hosmdo_init(STATE(s1), HOSMDO_STATE_SIZE, &p, delay1, 41 * 32), HOSMDO_OK);
    for (k = 0; k < 200; k++) {
        inputs_at(k, &in);
        EXPECT(hosmdo_step(STATE(s1), &in, 1e-3, &a), HOSMDO_OK);
    }
    EXPECT(hosmdo_saved_size(STATE(s1), NULL), HOSMDO_ERR_NULL_POINTER);
    EXPECT(hosmdo_saved_size(STATE(s1), &size), HOSMDO_OK);
    CHECK(size > 41 * 32 && size <= sizeof saved);
    EXPECT(hosmdo_save(STATE(s1), NULL, sizeof saved, &written), HOSMDO_ERR_NULL_POINTER);
    EXPECT(hosmdo_save(STATE(s1), saved, size - 1, &written), HOSMDO_ERR_BUFFER_TOO_SMALL);
    EXPECT(hosmdo_save(STATE(s1), saved, sizeof saved, &written), HOSMDO_OK);
    CHECK(written == size);
    EXPECT(hosmdo_save(STATE(s1), saved_copy, sizeof saved_copy, NULL), HOSMDO_OK);
    CHECK(memcmp(saved, saved_copy, size) == 0);

    memset(&s3, 0, sizeof s3);
    EXPECT(hosmdo_restore(STATE(s3), HOSMDO_STATE_SIZE, NULL, size, delay2, sizeof delay2),
           HOSMDO_ERR_NULL_POINTER);
    EXPECT(hosmdo_restore(STATE(s3), HOSMDO_STATE_SIZE, saved, size - 1, delay2,
                          sizeof delay2),
           HOSMDO_ERR_SAVED_STATE);
    saved_copy[size / 2] ^= 1;
    EXPECT(hosmdo_restore(STATE(s3), HOSMDO_STATE_SIZE, saved_copy, size, delay2,
                          sizeof delay2),
           HOSMDO_ERR_SAVED_STATE);
    saved_copy[size / 2] ^= 1;
    saved_copy[8] = 99; /* another format version */
    EXPECT(hosmdo_restore(STATE(s3), HOSMDO_STATE_SIZE, saved_copy, size, delay2,
                          sizeof delay2),
           HOSMDO_ERR_SAVED_STATE);
    EXPECT(hosmdo_restore(STATE(s3), HOSMDO_STATE_SIZE, saved, size, delay2, 40 * 32),
           HOSMDO_ERR_BUFFER_TOO_SMALL);
    EXPECT(hosmdo_restore(STATE(s3), HOSMDO_STATE_SIZE, saved, size, NULL, 0),
           HOSMDO_ERR_NULL_POINTER);
    EXPECT(hosmdo_step(STATE(s3), &in, 1e-3, &b), HOSMDO_ERR_NOT_INITIALIZED);
    EXPECT(hosmdo_restore(STATE(s3), HOSMDO_STATE_SIZE, saved, size, delay2, sizeof delay2),
           HOSMDO_OK);
    for (k = 200; k < 500; k++) {
        inputs_at(k, &in);
        if (hosmdo_step(STATE(s1), &in, 1e-3, &a) != HOSMDO_OK) same = 0;
        if (hosmdo_step(STATE(s3), &in, 1e-3, &b) != HOSMDO_OK) same = 0;
        if (memcmp(&a, &b, sizeof a) != 0) same = 0;
    }
    CHECK(same);
}

int main(void)
{
    test_static_queries();
    test_params();
    test_init();
    test_uninitialized();
    test_step_refusals();
    test_split_is_step();
    test_delay_line_full();
    test_saved_state();
    printf("%d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
