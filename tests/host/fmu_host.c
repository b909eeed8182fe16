/* A minimal FMI 2.0 Co-Simulation host in portable C, for running the FMU's binaries on the
 * platforms the tests cannot run natively: the Windows DLL under Wine and the aarch64 Linux
 * library under qemu-user, beside the linux64 library on the build machine
 * (tests/python/test_platforms.py compiles and runs it for each).
 *
 *   fmu_host LIBRARY RESOURCE_URI GUID VR_FILE
 *
 * VR_FILE lists the value references of the Real outputs, one per line. The host runs, with
 * every call checked:
 *   1. refusals: a wrong GUID (NULL, with a logged reason), calls on a NULL instance, a step
 *      before initialisation, an unknown value reference (each fmi2Error, each logged);
 *   2. a session on the calling thread: instantiate with the resource URI, set up, initialise,
 *      1 000 steps of 1 ms with every Real output read every 100 steps (printed as the bits
 *      of each double, so that platforms are compared exactly), the FMU state got,
 *      serialised, deserialised and set at step 500 with the next 100 steps repeated (they
 *      must give the same bits), terminate, free;
 *   3. the first 200 steps of the same session on a thread with a 128 KiB stack (the FMU
 *      runs its large calls on a helper thread there): the same bits as on the main thread;
 *   4. three cycles of load, session, unload, each ending with the library gone from the
 *      process, with the heap in use (glibc's mallinfo2, or the process heap walked on
 *      Windows, where Rust allocates) measured before the load, after the session (what the
 *      library holds once its instance is freed) and after the unload (what it left).
 * It prints one line per result and "HOST OK" at the end; any failed check prints
 * "FAIL ..." and exits 1.
 *
 *   fmu_host --trace LIBRARY RESOURCE_URI GUID STOP STEP TOLERANCE OUT_CSV REAL_VR INTEGER_VR
 *
 * runs one session from 0 to STOP with steps of STEP seconds (and the given relative
 * tolerance in fmi2SetupExperiment, as importers pass the DefaultExperiment's) and writes the CSV
 * "time,trolley.position,brake.eventCount" of the Real REAL_VR and the Integer INTEGER_VR at
 * every communication point (scripts/interop's rows for Wine and qemu-aarch64). */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdarg.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE lib_t;
#else
#include <dlfcn.h>
#include <malloc.h>
#include <pthread.h>
typedef void *lib_t;
#endif

typedef void *fmi2Component;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef int fmi2Status;
typedef char fmi2Byte;
enum { fmi2OK = 0, fmi2Warning = 1, fmi2Discard = 2, fmi2Error = 3, fmi2Fatal = 4 };
enum { fmi2ModelExchange = 0, fmi2CoSimulation = 1 };

typedef void (*logger_t)(void *, const char *, fmi2Status, const char *, const char *, ...);
typedef struct {
    logger_t logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*instantiate_t)(const char *, int, const char *, const char *,
                                       const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef fmi2Status (*setup_t)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean,
                              fmi2Real);
typedef fmi2Status (*comp_t)(fmi2Component);
typedef void (*free_t)(fmi2Component);
typedef fmi2Status (*do_step_t)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
typedef fmi2Status (*get_real_t)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
typedef fmi2Status (*get_integer_t)(fmi2Component, const fmi2ValueReference *, size_t, int *);
typedef fmi2Status (*get_state_t)(fmi2Component, fmi2FMUstate *);
typedef fmi2Status (*set_state_t)(fmi2Component, fmi2FMUstate);
typedef fmi2Status (*free_state_t)(fmi2Component, fmi2FMUstate *);
typedef fmi2Status (*state_size_t)(fmi2Component, fmi2FMUstate, size_t *);
typedef fmi2Status (*serialize_t)(fmi2Component, fmi2FMUstate, fmi2Byte *, size_t);
typedef fmi2Status (*deserialize_t)(fmi2Component, const fmi2Byte *, size_t, fmi2FMUstate *);
typedef const char *(*version_t)(void);

typedef struct {
    lib_t lib;
    version_t version, types_platform;
    instantiate_t instantiate;
    setup_t setup;
    comp_t enter, exit, terminate;
    free_t free_instance;
    do_step_t do_step;
    get_real_t get_real;
    get_integer_t get_integer;
    get_state_t get_state;
    set_state_t set_state;
    free_state_t free_state;
    state_size_t state_size;
    serialize_t serialize;
    deserialize_t deserialize;
} api_t;

static const char *g_lib, *g_uri, *g_guid;
static fmi2ValueReference g_vr[4096];
static size_t g_nvr;
static int g_failed;

#define STEPS 1000
#define EVERY 100
#define H 1e-3
#define SMALL_STEPS 200
/* the outputs read every EVERY steps of the main session, for the small-stack comparison */
static fmi2Real g_main_values[STEPS / EVERY + 1][4096];

static void fail(const char *what) {
    printf("FAIL %s\n", what);
    fflush(stdout);
    g_failed = 1;
}

/* ------------------------------------------------------------------ the callbacks */
static char g_last_log[1024];
static int g_logged;

static void logger(void *env, const char *name, fmi2Status status, const char *category,
                   const char *message, ...) {
    va_list ap;
    (void)env;
    (void)name;
    (void)category;
    va_start(ap, message);
    vsnprintf(g_last_log, sizeof g_last_log, message ? message : "(null)", ap);
    va_end(ap);
    g_logged++;
    (void)status;
}

static const fmi2CallbackFunctions g_callbacks = {logger, calloc, free, NULL, NULL};

/* ------------------------------------------------------------------ the library */
static void *symbol(lib_t lib, const char *name) {
#ifdef _WIN32
    return (void *)GetProcAddress(lib, name);
#else
    return dlsym(lib, name);
#endif
}

static int load(api_t *a) {
#ifdef _WIN32
    a->lib = LoadLibraryA(g_lib);
#else
    a->lib = dlopen(g_lib, RTLD_NOW | RTLD_LOCAL);
#endif
    if (!a->lib) {
        fail("the library does not load");
        return 0;
    }
#define SYM(field, type, name)                                                            \
    a->field = (type)symbol(a->lib, name);                                               \
    if (!a->field) {                                                                      \
        fail("missing export " name);                                                     \
        return 0;                                                                         \
    }
    SYM(version, version_t, "fmi2GetVersion")
    SYM(types_platform, version_t, "fmi2GetTypesPlatform")
    SYM(instantiate, instantiate_t, "fmi2Instantiate")
    SYM(setup, setup_t, "fmi2SetupExperiment")
    SYM(enter, comp_t, "fmi2EnterInitializationMode")
    SYM(exit, comp_t, "fmi2ExitInitializationMode")
    SYM(terminate, comp_t, "fmi2Terminate")
    SYM(free_instance, free_t, "fmi2FreeInstance")
    SYM(do_step, do_step_t, "fmi2DoStep")
    SYM(get_real, get_real_t, "fmi2GetReal")
    SYM(get_integer, get_integer_t, "fmi2GetInteger")
    SYM(get_state, get_state_t, "fmi2GetFMUstate")
    SYM(set_state, set_state_t, "fmi2SetFMUstate")
    SYM(free_state, free_state_t, "fmi2FreeFMUstate")
    SYM(state_size, state_size_t, "fmi2SerializedFMUstateSize")
    SYM(serialize, serialize_t, "fmi2SerializeFMUstate")
    SYM(deserialize, deserialize_t, "fmi2DeSerializeFMUstate")
#undef SYM
    return 1;
}

static void unload(api_t *a) {
#ifdef _WIN32
    FreeLibrary(a->lib);
#else
    dlclose(a->lib);
#endif
    a->lib = NULL;
}

/* whether the library is still mapped into the process */
static int is_loaded(void) {
#ifdef _WIN32
    const char *base = g_lib;
    const char *p;
    for (p = g_lib; *p; p++)
        if (*p == '\\' || *p == '/') base = p + 1;
    return GetModuleHandleA(base) != NULL;
#else
    void *h = dlopen(g_lib, RTLD_NOW | RTLD_NOLOAD);
    if (h) dlclose(h);
    return h != NULL;
#endif
}

static long long heap_in_use(void) {
#ifdef _WIN32
    PROCESS_HEAP_ENTRY e;
    long long busy = 0;
    HANDLE heap = GetProcessHeap();
    if (!HeapLock(heap)) return -1;
    e.lpData = NULL;
    while (HeapWalk(heap, &e))
        if (e.wFlags & PROCESS_HEAP_ENTRY_BUSY) busy += (long long)e.cbData;
    HeapUnlock(heap);
    return busy;
#else
    return (long long)mallinfo2().uordblks;
#endif
}

/* ------------------------------------------------------------------ output */
static void print_bits(const char *label, int step, const fmi2Real *v, size_t n) {
    static const char hex[] = "0123456789abcdef";
    size_t i;
    int k;
    printf("%s %d", label, step);
    for (i = 0; i < n; i++) {
        uint64_t b;
        char s[17];
        memcpy(&b, &v[i], sizeof b);
        for (k = 15; k >= 0; k--) {
            s[k] = hex[b & 15];
            b >>= 4;
        }
        s[16] = 0;
        printf(" %s", s);
    }
    printf("\n");
}

/* ------------------------------------------------------------------ the checks */
static void refusals(const api_t *a) {
    fmi2Component c;
    fmi2ValueReference bad = 0xFFFFFFF0u;
    fmi2Real v = 0;
    int before = g_logged;
    c = a->instantiate("refused", fmi2CoSimulation, "{not-the-guid}", g_uri, &g_callbacks, 0, 0);
    printf("REFUSAL wrong-guid instance=%s logged=%d\n", c ? "non-NULL" : "NULL",
           g_logged - before);
    if (c || g_logged == before) fail("a wrong GUID is not refused with a log message");
    if (a->do_step(NULL, 0.0, H, 1) != fmi2Error) fail("fmi2DoStep(NULL) is not fmi2Error");
    if (a->get_real(NULL, &bad, 1, &v) != fmi2Error) fail("fmi2GetReal(NULL) is not fmi2Error");
    c = a->instantiate("refusals", fmi2CoSimulation, g_guid, g_uri, &g_callbacks, 0, 0);
    if (!c) {
        fail("instantiation");
        printf("LOG %s\n", g_last_log);
        return;
    }
    before = g_logged;
    printf("REFUSAL step-before-init status=%d\n", a->do_step(c, 0.0, H, 1));
    if (g_logged == before) fail("a step before initialisation is not logged");
    if (a->setup(c, 0, 0.0, 0.0, 0, 0.0) != fmi2OK) fail("fmi2SetupExperiment");
    if (a->enter(c) != fmi2OK) fail("fmi2EnterInitializationMode");
    if (a->exit(c) != fmi2OK) fail("fmi2ExitInitializationMode");
    before = g_logged;
    printf("REFUSAL unknown-vr status=%d\n", a->get_real(c, &bad, 1, &v));
    if (g_logged == before) fail("an unknown value reference is not logged");
    a->free_instance(c);
    printf("REFUSAL last-log %s\n", g_last_log);
}

/* A session of `steps` steps; prints (or, with `compare`, checks against the main session)
 * the outputs every EVERY steps. With `state`, the FMU state round trip at step 500. */
static void session(const api_t *a, const char *label, int steps, int state, int compare) {
    fmi2Real v[4096];
    fmi2Component c;
    double t = 0.0;
    int k;
    c = a->instantiate(label, fmi2CoSimulation, g_guid, g_uri, &g_callbacks, 0, 0);
    if (!c) {
        fail("instantiation");
        printf("LOG %s\n", g_last_log);
        return;
    }
#define OK(call, what)                                                                     \
    if ((call) != fmi2OK) {                                                               \
        fail(what);                                                                       \
        printf("LOG %s\n", g_last_log);                                                   \
        a->free_instance(c);                                                              \
        return;                                                                           \
    }
    OK(a->setup(c, 1, 1e-6, 0.0, 0, 0.0), "fmi2SetupExperiment")
    OK(a->enter(c), "fmi2EnterInitializationMode")
    OK(a->exit(c), "fmi2ExitInitializationMode")
    for (k = 0; k <= steps; k++) {
        if (k % EVERY == 0) {
            OK(a->get_real(c, g_vr, g_nvr, v), "fmi2GetReal")
            if (compare) {
                if (memcmp(v, g_main_values[k / EVERY], g_nvr * sizeof v[0]) != 0) {
                    printf("DIFFERENT %s step %d\n", label, k);
                    fail("the outputs differ from the main thread's");
                }
            } else {
                memcpy(g_main_values[k / EVERY], v, g_nvr * sizeof v[0]);
                print_bits("VALUES", k, v, g_nvr);
            }
        }
        if (state && k == 500) {
            fmi2FMUstate s = NULL, copy = NULL;
            size_t size = 0, i;
            fmi2Byte *bytes;
            fmi2Real ahead[4096], again[4096];
            double t0 = t;
            int j;
            OK(a->get_state(c, &s), "fmi2GetFMUstate")
            OK(a->state_size(c, s, &size), "fmi2SerializedFMUstateSize")
            bytes = (fmi2Byte *)malloc(size);
            OK(a->serialize(c, s, bytes, size), "fmi2SerializeFMUstate")
            for (j = 0; j < 100; j++) OK(a->do_step(c, t0 + j * H, H, 1), "fmi2DoStep")
            OK(a->get_real(c, g_vr, g_nvr, ahead), "fmi2GetReal")
            OK(a->deserialize(c, bytes, size, &copy), "fmi2DeSerializeFMUstate")
            OK(a->set_state(c, copy), "fmi2SetFMUstate")
            for (j = 0; j < 100; j++) OK(a->do_step(c, t0 + j * H, H, 1), "fmi2DoStep")
            OK(a->get_real(c, g_vr, g_nvr, again), "fmi2GetReal")
            i = memcmp(ahead, again, g_nvr * sizeof ahead[0]) == 0;
            printf("STATE bytes=%lu repeated-steps=%s\n", (unsigned long)size,
                   i ? "identical" : "different");
            if (!i) fail("the restored state does not repeat the steps");
            /* back to the state of step 500, so that the run goes on as if nothing happened */
            OK(a->set_state(c, s), "fmi2SetFMUstate")
            OK(a->free_state(c, &copy), "fmi2FreeFMUstate")
            OK(a->free_state(c, &s), "fmi2FreeFMUstate")
            free(bytes);
        }
        if (k < steps) {
            OK(a->do_step(c, t, H, 1), "fmi2DoStep")
            t += H;
        }
    }
    OK(a->terminate(c), "fmi2Terminate")
#undef OK
    a->free_instance(c);
}

/* ------------------------------------------------------------------ the small thread */
static api_t *g_small_api;

#ifdef _WIN32
static DWORD WINAPI small_body(LPVOID arg) {
    (void)arg;
    session(g_small_api, "small-stack", SMALL_STEPS, 0, 1);
    return 0;
}
static int run_small(api_t *a) {
    HANDLE h;
    g_small_api = a;
    h = CreateThread(NULL, 128 * 1024, small_body, NULL, STACK_SIZE_PARAM_IS_A_RESERVATION,
                     NULL);
    if (!h) return 0;
    WaitForSingleObject(h, INFINITE);
    CloseHandle(h);
    return 1;
}
#else
static void *small_body(void *arg) {
    (void)arg;
    session(g_small_api, "small-stack", SMALL_STEPS, 0, 1);
    return NULL;
}
static int run_small(api_t *a) {
    pthread_attr_t attr;
    pthread_t th;
    g_small_api = a;
    pthread_attr_init(&attr);
    pthread_attr_setstacksize(&attr, 128 * 1024);
    if (pthread_create(&th, &attr, small_body, NULL) != 0) return 0;
    pthread_attr_destroy(&attr);
    pthread_join(th, NULL);
    return 1;
}
#endif

/* --trace: one session to `stop`, the two variables written at every communication point */
static int trace(int argc, char **argv) {
    api_t a;
    fmi2Component c;
    FILE *out;
    double stop, step, tol, t = 0.0;
    fmi2ValueReference pos, count;
    long k, n;
    if (argc != 11) {
        fprintf(stderr, "usage: fmu_host --trace LIBRARY RESOURCE_URI GUID STOP STEP TOLERANCE "
                        "OUT_CSV REAL_VR INTEGER_VR\n");
        return 2;
    }
    g_lib = argv[2];
    g_uri = argv[3];
    g_guid = argv[4];
    stop = atof(argv[5]);
    step = atof(argv[6]);
    tol = atof(argv[7]);
    pos = (fmi2ValueReference)strtoul(argv[9], NULL, 10);
    count = (fmi2ValueReference)strtoul(argv[10], NULL, 10);
    if (!(step > 0.0) || !(stop > 0.0) || !(tol > 0.0)) {
        fprintf(stderr, "fmu_host: STOP, STEP and TOLERANCE must be positive\n");
        return 2;
    }
    out = fopen(argv[8], "w");
    if (!out) {
        fprintf(stderr, "fmu_host: cannot write %s\n", argv[8]);
        return 2;
    }
    if (!load(&a)) return 1;
    c = a.instantiate("trace", fmi2CoSimulation, g_guid, g_uri, &g_callbacks, 0, 0);
    if (!c || a.setup(c, 1, tol, 0.0, 1, stop) != fmi2OK || a.enter(c) != fmi2OK ||
        a.exit(c) != fmi2OK) {
        fprintf(stderr, "fmu_host: error: the FMU does not initialise: %s\n", g_last_log);
        return 1;
    }
    fprintf(out, "time,trolley.position,brake.eventCount\n");
    n = (long)(stop / step + 0.5);
    for (k = 0; k <= n; k++) {
        fmi2Real x;
        int e;
        if (a.get_real(c, &pos, 1, &x) != fmi2OK || a.get_integer(c, &count, 1, &e) != fmi2OK) {
            fprintf(stderr, "fmu_host: error: fmi2Get at t = %g: %s\n", t, g_last_log);
            return 1;
        }
        fprintf(out, "%.17g,%.17g,%d\n", t, x, e);
        if (k < n) {
            if (a.do_step(c, t, step, 1) != fmi2OK) {
                fprintf(stderr, "fmu_host: error: fmi2DoStep at t = %g: %s\n", t, g_last_log);
                return 1;
            }
            t = (k + 1) * step;
        }
    }
    a.terminate(c);
    a.free_instance(c);
    fclose(out);
    unload(&a);
    return 0;
}

int main(int argc, char **argv) {
    api_t a;
    FILE *f;
    unsigned int vr;
    long long before, after;
    int cycle;
    if (argc > 1 && strcmp(argv[1], "--trace") == 0) return trace(argc, argv);
    if (argc != 5) {
        fprintf(stderr, "usage: fmu_host LIBRARY RESOURCE_URI GUID VR_FILE\n");
        return 2;
    }
    g_lib = argv[1];
    g_uri = argv[2];
    g_guid = argv[3];
    f = fopen(argv[4], "r");
    if (!f) {
        fprintf(stderr, "fmu_host: cannot read %s\n", argv[4]);
        return 2;
    }
    while (g_nvr < 4096 && fscanf(f, "%u", &vr) == 1) g_vr[g_nvr++] = vr;
    fclose(f);
    printf("OUTPUTS %lu\n", (unsigned long)g_nvr);

    if (!load(&a)) return 1;
    printf("VERSION %s %s\n", a.version(), a.types_platform());
    refusals(&a);
    session(&a, "main", STEPS, 1, 0);
    if (!run_small(&a)) fail("no thread with a 128 KiB stack");
    else printf("SMALL-STACK %d steps compared\n", SMALL_STEPS);
    unload(&a);
    printf("UNLOADED %s\n", is_loaded() ? "no" : "yes");
    if (is_loaded()) fail("the library stays loaded after unload");

    /* three more cycles, measured after the first one warmed up the C runtime: per cycle,
     * the heap the library holds after its instance is freed (its process-wide tables) and
     * what is left of it once it is unloaded (nothing, when unloading releases them) */
    for (cycle = 0; cycle < 3; cycle++) {
        long long held;
        before = heap_in_use();
        if (!load(&a)) return 1;
        session(&a, "cycle", 100, 0, 1);
        held = heap_in_use();
        unload(&a);
        after = heap_in_use();
        if (is_loaded()) fail("the library stays loaded after unload");
        printf("RELOAD %d held=%lld left=%lld bytes\n", cycle + 1, held - before, after - before);
    }
    printf(g_failed ? "HOST FAILED\n" : "HOST OK\n");
    return g_failed ? 1 : 0;
}
