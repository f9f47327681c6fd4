/*
 * What the two native FMI 2.0 co-simulation wrappers (vessel_fmu2.c for
 * Vessel.fmu, motion_fmu2.c for MotionControl.fmu) share: logging through
 * the host's logger, the refusal of a call (fmi2Error with a logged
 * "<function>: <why>"), the range check of a value, the check of a
 * communication step size, and the FMI functions that are the same in both
 * (platform and version, debug logging, experiment start time, no Boolean
 * or String variables, no FMU state, no derivatives, the status queries).
 *
 * Include it once, after fmi2Functions.h, with FMU2_COMP defined as the
 * wrapper's instance type: a struct with the members
 *   const fmi2CallbackFunctions *cb; char *name; fmi2Boolean logging; double time;
 * Both build functions in hil.fmu.native copy it next to the wrapper.
 */
#ifndef FMU2_COMMON_H
#define FMU2_COMMON_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

#ifndef FMU2_COMP
#error "define FMU2_COMP (the instance type) before including fmu2_common.h"
#endif

/* A message to the host's logger; an fmi2OK one only while debug logging is on. */
static void logmsg(FMU2_COMP *c, fmi2Status status, const char *category, const char *fmt, ...) {
    char buf[600];
    va_list ap;
    if (!c || !c->cb || !c->cb->logger) return;
    if (status == fmi2OK && !c->logging) return;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    c->cb->logger(c->cb->componentEnvironment, c->name, status, category, "%s", buf);
}

/* Refuse the call fn: log "fn: msg" as an error and return fmi2Error. */
static fmi2Status fail(FMU2_COMP *c, const char *fn, const char *msg) {
    logmsg(c, fmi2Error, "logStatusError", "%s: %s", fn, msg);
    return fmi2Error;
}

/* Why value v is not valid for the variable `name` [unit] with range [lo, hi]
 * (NULL when it is); the text goes to buf. nonfinite_tail ends the message
 * for a value that is not finite. */
static const char *range_problem_of(const char *name, const char *unit, double lo, double hi, double v,
                                    const char *nonfinite_tail, char *buf, size_t n) {
    if (!isfinite(v)) {
        snprintf(buf, n, "%s: expected a finite number, got %g%s", name, v, nonfinite_tail);
        return buf;
    }
    if (v < lo || v > hi) {
        snprintf(buf, n, "%s: %.17g %s is outside its range [%.17g, %.17g] %s; value not taken",
                 name, v, unit, lo, hi, unit);
        return buf;
    }
    return NULL;
}

/* Why the communication step h is not valid for an FMU whose longest step is max_step
 * (NULL when it is); the text goes to buf. */
static const char *step_size_problem(double h, double max_step, char *buf, size_t n) {
    if (!(h > 0.0) || !isfinite(h)) {
        snprintf(buf, n, "communication step size must be a finite number > 0, got %g s", h);
        return buf;
    }
    if (h > max_step) {
        snprintf(buf, n, "communication step %g s is longer than the maximum step %g s of this FMU", h, max_step);
        return buf;
    }
    return NULL;
}

/* ------------------------------------------------------- the same in both */
const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component comp, fmi2Boolean on, size_t n, const fmi2String cats[]) {
    (void)n; (void)cats;
    ((FMU2_COMP *)comp)->logging = on;
    return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component comp, fmi2Boolean tolDef, fmi2Real tol,
                               fmi2Real startTime, fmi2Boolean stopDef, fmi2Real stopTime) {
    (void)tolDef; (void)tol; (void)stopDef; (void)stopTime;
    ((FMU2_COMP *)comp)->time = startTime;
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
    (void)vr; (void)value;
    return nvr ? fail((FMU2_COMP *)comp, "fmi2GetBoolean", "this FMU has no Boolean variables") : fmi2OK;
}
fmi2Status fmi2SetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
    (void)vr; (void)value;
    return nvr ? fail((FMU2_COMP *)comp, "fmi2SetBoolean", "this FMU has no Boolean variables") : fmi2OK;
}
fmi2Status fmi2GetString(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
    (void)vr; (void)value;
    return nvr ? fail((FMU2_COMP *)comp, "fmi2GetString", "this FMU has no String variables") : fmi2OK;
}
fmi2Status fmi2SetString(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
    (void)vr; (void)value;
    return nvr ? fail((FMU2_COMP *)comp, "fmi2SetString", "this FMU has no String variables") : fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component comp) { (void)comp; return fmi2Error; }

/* not supported by these FMUs */
fmi2Status fmi2GetFMUstate(fmi2Component comp, fmi2FMUstate *s) { (void)s; return fail((FMU2_COMP *)comp, "fmi2GetFMUstate", "not supported"); }
fmi2Status fmi2SetFMUstate(fmi2Component comp, fmi2FMUstate s) { (void)s; return fail((FMU2_COMP *)comp, "fmi2SetFMUstate", "not supported"); }
fmi2Status fmi2FreeFMUstate(fmi2Component comp, fmi2FMUstate *s) { (void)s; return fail((FMU2_COMP *)comp, "fmi2FreeFMUstate", "not supported"); }
fmi2Status fmi2SerializedFMUstateSize(fmi2Component comp, fmi2FMUstate s, size_t *n) { (void)s; (void)n; return fail((FMU2_COMP *)comp, "fmi2SerializedFMUstateSize", "not supported"); }
fmi2Status fmi2SerializeFMUstate(fmi2Component comp, fmi2FMUstate s, fmi2Byte b[], size_t n) { (void)s; (void)b; (void)n; return fail((FMU2_COMP *)comp, "fmi2SerializeFMUstate", "not supported"); }
fmi2Status fmi2DeSerializeFMUstate(fmi2Component comp, const fmi2Byte b[], size_t n, fmi2FMUstate *s) { (void)b; (void)n; (void)s; return fail((FMU2_COMP *)comp, "fmi2DeSerializeFMUstate", "not supported"); }
fmi2Status fmi2GetDirectionalDerivative(fmi2Component comp, const fmi2ValueReference a[], size_t na, const fmi2ValueReference b[], size_t nb, const fmi2Real dv[], fmi2Real df[]) {
    (void)a; (void)na; (void)b; (void)nb; (void)dv; (void)df;
    return fail((FMU2_COMP *)comp, "fmi2GetDirectionalDerivative", "not supported");
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component comp, const fmi2ValueReference vr[], size_t n, const fmi2Integer o[], const fmi2Real v[]) {
    (void)vr; (void)n; (void)o; (void)v;
    return fail((FMU2_COMP *)comp, "fmi2SetRealInputDerivatives", "not supported");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component comp, const fmi2ValueReference vr[], size_t n, const fmi2Integer o[], fmi2Real v[]) {
    (void)vr; (void)n; (void)o; (void)v;
    return fail((FMU2_COMP *)comp, "fmi2GetRealOutputDerivatives", "not supported");
}

fmi2Status fmi2GetStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Status *v) { (void)comp; (void)s; *v = fmi2OK; return fmi2OK; }
fmi2Status fmi2GetRealStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Real *v) {
    if (s == fmi2LastSuccessfulTime) { *v = ((FMU2_COMP *)comp)->time; return fmi2OK; }
    return fmi2Discard;
}
fmi2Status fmi2GetIntegerStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Integer *v) { (void)comp; (void)s; (void)v; return fmi2Discard; }
fmi2Status fmi2GetBooleanStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Boolean *v) { (void)comp; (void)s; (void)v; return fmi2Discard; }
fmi2Status fmi2GetStringStatus(fmi2Component comp, const fmi2StatusKind s, fmi2String *v) { (void)comp; (void)s; (void)v; return fmi2Discard; }

#endif
