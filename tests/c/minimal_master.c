/* A minimal FMI 2.0 co-simulation master in C, as a user's own tool would be: it dlopens the
 * three FMU binaries and either
 *
 *   minimal_master loop CONFIG OUT.bin   couples them Gauss-Seidel (the order of
 *                                        scripts/cosim.py) and writes, per communication point,
 *                                        the reference angles and the plant's angles as doubles;
 *   minimal_master hostile CONFIG        makes the calls a careless or hostile master makes
 *                                        (double frees, freed and foreign handles, NULL arrays,
 *                                        calls in the wrong state, NaN, a sliver of a step,
 *                                        damaged FMU states) and checks every answer.
 *
 * CONFIG, written by tests/python/test_c_master.py from the model descriptions:
 *   fmu <reference|controller|plant> <path to .so> <GUID>
 *   vrs <list name> <n> <vr> ...      ref_out ctl_in ctl_u plant_meas plant_u plant_dtau
 *   run <steps> <step size> <stop time>
 *
 * Exit status 0 when everything answered as the standard and the README say; each finding is one
 * line on stdout. Run it under valgrind to see that nothing reads freed or foreign memory. */
#define _POSIX_C_SOURCE 200809L
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The FMI 2.0 types this master needs (fmi2TypesPlatform.h, "default"). */
typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Byte;
typedef const char *fmi2String;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String,
                                   fmi2String, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef struct {
    const char *role;
    void *lib;
    char guid[128];
    fmi2Component (*Instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String,
                                 const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
    void (*FreeInstance)(fmi2Component);
    fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean,
                                  fmi2Real);
    fmi2Status (*EnterInitializationMode)(fmi2Component);
    fmi2Status (*ExitInitializationMode)(fmi2Component);
    fmi2Status (*Terminate)(fmi2Component);
    fmi2Status (*Reset)(fmi2Component);
    fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
    fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
    fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
    fmi2Status (*GetFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SetFMUstate)(fmi2Component, fmi2FMUstate);
    fmi2Status (*FreeFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SerializedFMUstateSize)(fmi2Component, fmi2FMUstate, size_t *);
    fmi2Status (*SerializeFMUstate)(fmi2Component, fmi2FMUstate, fmi2Byte *, size_t);
    fmi2Status (*DeSerializeFMUstate)(fmi2Component, const fmi2Byte *, size_t, fmi2FMUstate *);
    fmi2Status (*CancelStep)(fmi2Component);
} Fmu;

enum { REFERENCE, CONTROLLER, PLANT, N_FMUS };
enum { REF_OUT, CTL_IN, CTL_U, PLANT_MEAS, PLANT_U, PLANT_DTAU, N_LISTS };
static const char *ROLES[N_FMUS] = {"reference", "controller", "plant"};
static const char *LISTS[N_LISTS] = {"ref_out", "ctl_in", "ctl_u", "plant_meas", "plant_u",
                                     "plant_dtau"};

static Fmu fmus[N_FMUS];
static fmi2ValueReference vrs[N_LISTS][32];
static size_t n_vrs[N_LISTS];
static long steps;
static double step_size, stop_time;
static int findings;

/* The logger counts what each call said: a refusal must come with a message. */
static int messages;
static char last_message[1024];

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list ap;
    (void)env;
    (void)name;
    (void)status;
    (void)category;
    va_start(ap, message);
    vsnprintf(last_message, sizeof last_message, message, ap);
    va_end(ap);
    messages++;
}

static const fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};

static void finding(const char *role, const char *what) {
    printf("FINDING %s: %s\n", role, what);
    findings++;
}

static void *symbol(void *lib, const char *name) {
    void *p = dlsym(lib, name);
    if (!p) {
        fprintf(stderr, "missing symbol %s\n", name);
        exit(2);
    }
    return p;
}

/* Function pointers come from dlsym as void*; POSIX guarantees the conversion works. */
#define LOAD(f, name) *(void **)(&(f)->name) = symbol((f)->lib, "fmi2" #name)

static void load(Fmu *f, const char *path) {
    f->lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!f->lib) {
        fprintf(stderr, "dlopen %s: %s\n", path, dlerror());
        exit(2);
    }
    LOAD(f, Instantiate);
    LOAD(f, FreeInstance);
    LOAD(f, SetupExperiment);
    LOAD(f, EnterInitializationMode);
    LOAD(f, ExitInitializationMode);
    LOAD(f, Terminate);
    LOAD(f, Reset);
    LOAD(f, GetReal);
    LOAD(f, SetReal);
    LOAD(f, DoStep);
    LOAD(f, GetFMUstate);
    LOAD(f, SetFMUstate);
    LOAD(f, FreeFMUstate);
    LOAD(f, SerializedFMUstateSize);
    LOAD(f, SerializeFMUstate);
    LOAD(f, DeSerializeFMUstate);
    LOAD(f, CancelStep);
}

static void read_config(const char *path) {
    char word[64], role[64], so[4096], guid[128];
    FILE *in = fopen(path, "r");
    if (!in) {
        perror(path);
        exit(2);
    }
    while (fscanf(in, "%63s", word) == 1) {
        int i;
        if (strcmp(word, "fmu") == 0 && fscanf(in, "%63s %4095s %127s", role, so, guid) == 3) {
            for (i = 0; i < N_FMUS; i++) {
                if (strcmp(role, ROLES[i]) == 0) {
                    fmus[i].role = ROLES[i];
                    strcpy(fmus[i].guid, guid);
                    load(&fmus[i], so);
                }
            }
        } else if (strcmp(word, "vrs") == 0 && fscanf(in, "%63s", role) == 1) {
            size_t n, k;
            if (fscanf(in, "%zu", &n) != 1 || n > 32) {
                exit(2);
            }
            for (i = 0; i < N_LISTS; i++) {
                if (strcmp(role, LISTS[i]) == 0) {
                    n_vrs[i] = n;
                    for (k = 0; k < n; k++) {
                        if (fscanf(in, "%u", &vrs[i][k]) != 1) {
                            exit(2);
                        }
                    }
                }
            }
        } else if (strcmp(word, "run") == 0) {
            if (fscanf(in, "%ld %lf %lf", &steps, &step_size, &stop_time) != 3) {
                exit(2);
            }
        } else {
            fprintf(stderr, "bad config line at %s\n", word);
            exit(2);
        }
    }
    fclose(in);
}

static fmi2Component start(Fmu *f, double stop) {
    fmi2Component c = f->Instantiate(f->role, fmi2CoSimulation, f->guid, "", &callbacks, 0, 0);
    if (!c || f->SetupExperiment(c, 0, 0.0, 0.0, 1, stop) != fmi2OK ||
        f->EnterInitializationMode(c) != fmi2OK) {
        fprintf(stderr, "%s: cannot start: %s\n", f->role, last_message);
        exit(3);
    }
    return c;
}

static void check(int ok, const char *role, const char *what) {
    if (!ok) {
        finding(role, what);
    }
}

/* --- the closed loop --------------------------------------------------------------------- */

static int loop(const char *out_path) {
    static const double disturbance[3] = {0.05, -0.05, 0.05};
    fmi2Component c[N_FMUS];
    double ref[12], meas[9], inputs[21], u[3], row[6];
    long k;
    int i;
    FILE *out = fopen(out_path, "wb");
    if (!out) {
        perror(out_path);
        return 2;
    }
    for (i = 0; i < N_FMUS; i++) {
        c[i] = start(&fmus[i], stop_time);
    }
    fmus[PLANT].SetReal(c[PLANT], vrs[PLANT_DTAU], 3, disturbance);
    for (i = 0; i < N_FMUS; i++) {
        fmus[i].ExitInitializationMode(c[i]);
    }
    for (k = 0; k <= steps; k++) {
        double t = (double)k * step_size;
        fmi2Status s = fmus[REFERENCE].GetReal(c[REFERENCE], vrs[REF_OUT], 12, ref);
        s |= fmus[PLANT].GetReal(c[PLANT], vrs[PLANT_MEAS], 9, meas);
        memcpy(inputs, meas, sizeof meas);
        memcpy(inputs + 9, ref, sizeof ref);
        s |= fmus[CONTROLLER].SetReal(c[CONTROLLER], vrs[CTL_IN], 21, inputs);
        s |= fmus[CONTROLLER].GetReal(c[CONTROLLER], vrs[CTL_U], 3, u);
        s |= fmus[PLANT].SetReal(c[PLANT], vrs[PLANT_U], 3, u);
        memcpy(row, ref, 3 * sizeof(double));
        memcpy(row + 3, meas, 3 * sizeof(double));
        fwrite(row, sizeof(double), 6, out);
        if (s != fmi2OK) {
            fprintf(stderr, "a call failed at t = %g: %s\n", t, last_message);
            return 3;
        }
        if (k == steps) {
            break;
        }
        for (i = 0; i < N_FMUS; i++) {
            if (fmus[i].DoStep(c[i], t, step_size, 1) != fmi2OK) {
                fprintf(stderr, "%s: fmi2DoStep at t = %g: %s\n", ROLES[i], t, last_message);
                return 3;
            }
        }
    }
    fclose(out);
    for (i = 0; i < N_FMUS; i++) {
        fmus[i].Terminate(c[i]);
        fmus[i].FreeInstance(c[i]);
    }
    return 0;
}

/* --- hostile calls ----------------------------------------------------------------------- */

/* A refused call must answer fmi2Error with a logged message. */
static void refused(fmi2Status s, const char *role, const char *what, int before) {
    char line[256];
    if (s != fmi2Error) {
        snprintf(line, sizeof line, "%s: status %d, expected fmi2Error", what, (int)s);
        finding(role, line);
    } else if (messages == before) {
        snprintf(line, sizeof line, "%s: refused without a message", what);
        finding(role, line);
    }
}

static void hostile(Fmu *f, Fmu *other) {
    const char *r = f->role;
    fmi2ValueReference vr = 0;
    double x = NAN, y = 0.0;
    size_t size = 0;
    fmi2FMUstate s = NULL, stale;
    fmi2Byte *bytes;
    int before;
    fmi2Component c, freed, foreign = (fmi2Component)(uintptr_t)0x10, theirs;

    /* Freed and double-freed handles, a foreign pointer, another FMU's instance. */
    freed = f->Instantiate("freed", fmi2CoSimulation, f->guid, "", &callbacks, 0, 0);
    check(freed != NULL, r, "instantiate");
    f->FreeInstance(freed);
    f->FreeInstance(freed);
    check(f->Terminate(freed) == fmi2Error, r, "fmi2Terminate on a freed handle");
    check(f->DoStep(freed, 0.0, 1e-3, 1) == fmi2Error, r, "fmi2DoStep on a freed handle");
    check(f->Terminate(foreign) == fmi2Error, r, "fmi2Terminate((void*)0x10)");
    f->FreeInstance(foreign);
    f->FreeInstance(NULL);
    theirs = start(other, 1.0);
    check(f->Reset(theirs) == fmi2Error, r, "fmi2Reset on another FMU's instance");
    check(other->ExitInitializationMode(theirs) == fmi2OK, other->role, "untouched by the other");
    other->FreeInstance(theirs);
    check(f->Instantiate("wrong", fmi2CoSimulation, "{0}", "", &callbacks, 0, 0) == NULL, r,
          "a wrong GUID is refused");
    check(f->Instantiate(" ", fmi2CoSimulation, f->guid, "", &callbacks, 0, 0) == NULL, r,
          "a blank instance name is refused");

    /* Wrong state first, then bad arguments. */
    c = f->Instantiate(r, fmi2CoSimulation, f->guid, "", &callbacks, 0, 0);
    before = messages;
    refused(f->DoStep(c, 0.0, 1e-3, 1), r, "fmi2DoStep before initialization", before);
    before = messages;
    refused(f->GetReal(c, NULL, 1, NULL), r, "fmi2GetReal in Instantiated with NULL arrays",
            before);
    check(strstr(last_message, "illegal call sequence") != NULL, r,
          "the state is judged before the arguments");
    f->SetupExperiment(c, 0, 0.0, 0.0, 1, 1.0);
    f->EnterInitializationMode(c);
    before = messages;
    refused(f->SetReal(c, &vr, 1, NULL), r, "fmi2SetReal with a NULL value array", before);
    f->ExitInitializationMode(c);
    before = messages;
    refused(f->SetReal(c, vrs[PLANT_U], 1, &x), r, "fmi2SetReal(NaN)", before);
    before = messages;
    refused(f->CancelStep(c), r, "fmi2CancelStep", before);
    before = messages;
    refused(f->DoStep(c, 0.0, -1.0, 1), r, "a negative step", before);
    refused(f->DoStep(c, 0.5, 1e-3, 1), r, "a step from the wrong time", before);
    check(f->DoStep(c, 0.0, 1e-3, 1) == fmi2OK, r, "a good step after refused ones");
    check(f->DoStep(c, 1e-3, 2.5e-11, 1) == fmi2OK, r, "a step shorter than a tick");

    /* FMU states: round trip, damaged bytes, freed twice, foreign. */
    check(f->GetFMUstate(c, &s) == fmi2OK && s != NULL, r, "fmi2GetFMUstate");
    check(f->SerializedFMUstateSize(c, s, &size) == fmi2OK && size > 0, r, "state size");
    bytes = malloc(size);
    check(f->SerializeFMUstate(c, s, bytes, size) == fmi2OK, r, "serialize");
    stale = s;
    check(f->FreeFMUstate(c, &s) == fmi2OK && s == NULL, r, "free the state");
    before = messages;
    refused(f->FreeFMUstate(c, &stale), r, "free a state twice", before);
    refused(f->SetFMUstate(c, stale), r, "set a freed state", before);
    refused(f->SetFMUstate(c, (fmi2FMUstate)(uintptr_t)0x10), r, "set a foreign state", before);
    check(f->DeSerializeFMUstate(c, bytes, size, &s) == fmi2OK, r, "deserialize");
    check(f->SetFMUstate(c, s) == fmi2OK, r, "set the deserialized state");
    f->FreeFMUstate(c, &s);
    bytes[size / 2] ^= 0x20;
    before = messages;
    refused(f->DeSerializeFMUstate(c, bytes, size, &s), r, "deserialize damaged bytes", before);
    refused(f->DeSerializeFMUstate(c, bytes, size / 3, &s), r, "deserialize short bytes", before);
    free(bytes);
    check(f->GetReal(c, &vr, 1, &y) == fmi2OK, r, "still usable after the refusals");
    f->Terminate(c);
    f->FreeInstance(c);
    /* A state held when its instance is freed goes with it (valgrind sees no leak). */
    c = start(f, 1.0);
    f->ExitInitializationMode(c);
    f->GetFMUstate(c, &s);
    f->FreeInstance(c);
}

int main(int argc, char **argv) {
    if (argc < 3) {
        fprintf(stderr, "usage: %s loop CONFIG OUT.bin | hostile CONFIG\n", argv[0]);
        return 2;
    }
    read_config(argv[2]);
    if (strcmp(argv[1], "loop") == 0 && argc == 4) {
        return loop(argv[3]);
    }
    if (strcmp(argv[1], "hostile") == 0) {
        int i;
        for (i = 0; i < N_FMUS; i++) {
            hostile(&fmus[i], &fmus[(i + 1) % N_FMUS]);
        }
        /* No dlclose: what the libraries keep for the whole process (the handle registry)
           stays reachable, so valgrind reports only real leaks. */
        printf("%d findings\n", findings);
        return findings ? 1 : 0;
    }
    return 2;
}
