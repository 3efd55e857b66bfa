//! The FMI 2.0 co-simulation C interface: its types and its 34 functions, written here
//! (no FMI crate covers FMI 2.0 export well, and bindgen would need libclang). Every entry
//! point catches panics; every failure is one line through the importer's logger and
//! `fmi2Error` (`fmi2Fatal` for a panic), never an abort and never NaN out.
//!
//! Capabilities, as the model description declares them: variable communication steps
//! (whole plant steps), get and set FMU state (a copy of the whole run: a run rolled back
//! and re-stepped equals the one that never was), no serialization, no directional
//! derivatives, no input derivatives, no asynchronous steps.

#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

use crate::instance::Instance;
use crate::kind::Kind;
use crate::variables::{variables, Causality, Variable};

pub type Fmi2Component = *mut c_void;
pub type Fmi2State = *mut c_void;
pub type Fmi2ValueReference = u32;
pub type Fmi2Real = f64;
pub type Fmi2Integer = c_int;
pub type Fmi2Boolean = c_int;
pub type Fmi2String = *const c_char;

#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fmi2Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

pub type Logger = unsafe extern "C" fn(
    env: *mut c_void,
    instance_name: Fmi2String,
    status: Fmi2Status,
    category: Fmi2String,
    message: Fmi2String,
    ...
);

#[repr(C)]
#[derive(Clone, Copy)]
pub struct CallbackFunctions {
    pub logger: Option<Logger>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, Fmi2Status)>,
    pub component_environment: *mut c_void,
}

/// fmi2Type: 1 co-simulation.
const FMI2_COSIMULATION: c_int = 1;

/// An instance as the importer holds it.
struct Component {
    instance: Instance,
    name: CString,
    callbacks: CallbackFunctions,
    /// A step failed: only reset, terminate, free or a state restore may follow.
    failed: bool,
    /// Strings handed out by fmi2GetString, alive until the next call.
    strings: Vec<CString>,
}

impl Component {
    fn log(&self, status: Fmi2Status, category: &str, message: &str) {
        if let Some(logger) = self.callbacks.logger {
            let cat = CString::new(category).unwrap_or_default();
            let msg = CString::new(message.replace('\0', " ")).unwrap_or_default();
            // SAFETY: the importer's logger, called as FMI 2.0 specifies: a printf format
            // ("%s") and one string argument.
            unsafe {
                logger(
                    self.callbacks.component_environment,
                    self.name.as_ptr(),
                    status,
                    cat.as_ptr(),
                    c"%s".as_ptr(),
                    msg.as_ptr(),
                );
            }
        }
    }

    /// `Err(message)` becomes one logged line and `fmi2Error`.
    fn report(&mut self, function: &str, r: Result<(), String>) -> Fmi2Status {
        match r {
            Ok(()) => Fmi2Status::Ok,
            Err(e) => {
                self.log(
                    Fmi2Status::Error,
                    "logStatusError",
                    &format!("{function}: {e}"),
                );
                Fmi2Status::Error
            }
        }
    }

    fn variable(&self, vr: Fmi2ValueReference) -> Result<&'static Variable, String> {
        variables(self.instance.kind)
            .get(vr as usize)
            .ok_or_else(|| format!("no variable with value reference {vr}"))
    }

    /// A parameter may be set only before initialization ends.
    fn check_settable(&self, v: &Variable) -> Result<(), String> {
        if v.causality == Causality::Parameter && self.instance.locked() {
            return Err(format!(
                "{} is a structural parameter: it is set before fmi2ExitInitializationMode",
                v.name
            ));
        }
        Ok(())
    }
}

/// Runs `f` on the component, a panic caught and reported as `fmi2Fatal`.
unsafe fn with(
    c: Fmi2Component,
    function: &str,
    f: impl FnOnce(&mut Component) -> Fmi2Status,
) -> Fmi2Status {
    if c.is_null() {
        return Fmi2Status::Error;
    }
    // SAFETY: `c` is a pointer fmi2Instantiate returned and the importer has not freed.
    let comp = unsafe { &mut *(c as *mut Component) };
    match catch_unwind(AssertUnwindSafe(|| f(comp))) {
        Ok(s) => s,
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "a panic".to_string());
            comp.failed = true;
            comp.log(
                Fmi2Status::Fatal,
                "logStatusFatal",
                &format!("{function}: internal error: {what}"),
            );
            Fmi2Status::Fatal
        }
    }
}

/// The slice behind a C array of `n` (empty for n = 0, whatever the pointer).
unsafe fn slice<'a, T>(p: *const T, n: usize) -> &'a [T] {
    if n == 0 || p.is_null() {
        &[]
    } else {
        // SAFETY: the importer passes `n` valid elements.
        unsafe { std::slice::from_raw_parts(p, n) }
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> &'a mut [T] {
    if n == 0 || p.is_null() {
        &mut []
    } else {
        // SAFETY: the importer passes room for `n` elements.
        unsafe { std::slice::from_raw_parts_mut(p, n) }
    }
}

unsafe fn string<'a>(s: Fmi2String) -> &'a str {
    if s.is_null() {
        ""
    } else {
        // SAFETY: a NUL-terminated string from the importer.
        unsafe { CStr::from_ptr(s) }.to_str().unwrap_or("")
    }
}

/// `file:///path/to/resources` (percent-encoded) to a path.
fn resource_path(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file://")?;
    let rest = rest.strip_prefix("localhost").unwrap_or(rest);
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = bytes
            .get(i + 1..i + 3)
            .and_then(|h| std::str::from_utf8(h).ok())
            .and_then(|h| u8::from_str_radix(h, 16).ok());
        match (bytes[i], hex) {
            (b'%', Some(b)) => {
                out.push(b);
                i += 3;
            }
            (b, _) => {
                out.push(b);
                i += 1;
            }
        }
    }
    Some(PathBuf::from(String::from_utf8(out).ok()?))
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> Fmi2String {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> Fmi2String {
    c"2.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    _logging_on: Fmi2Boolean,
    _n: usize,
    _categories: *const Fmi2String,
) -> Fmi2Status {
    // Nothing to switch: the FMU logs only its errors, which FMI 2.0 lets through either way.
    unsafe { with(c, "fmi2SetDebugLogging", |_| Fmi2Status::Ok) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: Fmi2String,
    fmu_type: c_int,
    guid: Fmi2String,
    resource_location: Fmi2String,
    functions: *const CallbackFunctions,
    _visible: Fmi2Boolean,
    _logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let made = catch_unwind(|| {
        // SAFETY: the importer's strings and callbacks, valid for this call.
        let (name, guid, resources) = unsafe {
            (
                string(instance_name),
                string(guid),
                string(resource_location),
            )
        };
        let callbacks = if functions.is_null() {
            None
        } else {
            // SAFETY: copied by value, as the standard allows.
            Some(unsafe { *functions })
        };
        let callbacks = callbacks.unwrap_or(CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        });
        let mut comp = Component {
            instance: Instance::new(Kind::Plant, resource_path(resources)),
            name: CString::new(name).unwrap_or_default(),
            callbacks,
            failed: false,
            strings: Vec::new(),
        };
        let Some(kind) = Kind::from_guid(guid) else {
            comp.log(
                Fmi2Status::Error,
                "logStatusError",
                &format!(
                    "fmi2Instantiate: guid = {guid}: not one of this library's FMUs ({})",
                    Kind::ALL.map(|k| k.guid()).join(", ")
                ),
            );
            return std::ptr::null_mut();
        };
        if fmu_type != FMI2_COSIMULATION {
            comp.log(
                Fmi2Status::Error,
                "logStatusError",
                &format!(
                    "fmi2Instantiate: fmuType = {fmu_type}: this FMU is co-simulation only (1)"
                ),
            );
            return std::ptr::null_mut();
        }
        comp.instance = Instance::new(kind, resource_path(resources));
        Box::into_raw(Box::new(comp)) as Fmi2Component
    });
    made.unwrap_or(std::ptr::null_mut())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: made by fmi2Instantiate, freed once.
        drop(unsafe { Box::from_raw(c as *mut Component) });
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: Fmi2Real,
    start_time: Fmi2Real,
    _stop_time_defined: Fmi2Boolean,
    _stop_time: Fmi2Real,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2SetupExperiment", |comp| {
            let r = if start_time == 0.0 {
                Ok(())
            } else {
                Err(format!("startTime = {start_time}: the twin starts at 0 s"))
            };
            comp.report("fmi2SetupExperiment", r)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    unsafe { with(c, "fmi2EnterInitializationMode", |_| Fmi2Status::Ok) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with(c, "fmi2ExitInitializationMode", |comp| {
            let r = comp.instance.lock().map_err(|e| e.to_string());
            comp.report("fmi2ExitInitializationMode", r)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    unsafe { with(c, "fmi2Terminate", |_| Fmi2Status::Ok) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with(c, "fmi2Reset", |comp| {
            comp.instance.reset();
            comp.failed = false;
            Fmi2Status::Ok
        })
    }
}

macro_rules! getter {
    ($fn:ident, $t:ty, $get:expr) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fn(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            n: usize,
            value: *mut $t,
        ) -> Fmi2Status {
            unsafe {
                with(c, stringify!($fn), |comp| {
                    let (vr, value) = (slice(vr, n), slice_mut(value, n));
                    if let Err(e) = comp.instance.ensure_run() {
                        return comp.report(stringify!($fn), Err(e.to_string()));
                    }
                    let mut r = Ok(());
                    for (k, &v) in vr.iter().enumerate() {
                        match comp.variable(v).and_then(|var| $get(comp, var)) {
                            Ok(x) => value[k] = x,
                            Err(e) => {
                                r = Err(e);
                                break;
                            }
                        }
                    }
                    comp.report(stringify!($fn), r)
                })
            }
        }
    };
}

fn get_real(comp: &mut Component, v: &Variable) -> Result<f64, String> {
    v.real(&comp.instance)
        .ok_or_else(|| format!("{} is not a Real", v.name))
}

fn get_integer(comp: &mut Component, v: &Variable) -> Result<c_int, String> {
    match v.get(&comp.instance) {
        crate::variables::Value::Integer(i) => Ok(i),
        _ => Err(format!("{} is not an Integer", v.name)),
    }
}

fn get_boolean(comp: &mut Component, v: &Variable) -> Result<c_int, String> {
    match v.get(&comp.instance) {
        crate::variables::Value::Boolean(b) => Ok(b as c_int),
        _ => Err(format!("{} is not a Boolean", v.name)),
    }
}

fn get_string(comp: &mut Component, v: &Variable) -> Result<Fmi2String, String> {
    match v.get(&comp.instance) {
        crate::variables::Value::String(s) => {
            let s = CString::new(s).unwrap_or_default();
            let p = s.as_ptr();
            comp.strings.push(s);
            Ok(p)
        }
        _ => Err(format!("{} is not a String", v.name)),
    }
}

getter!(fmi2GetReal, Fmi2Real, get_real);
getter!(fmi2GetInteger, Fmi2Integer, get_integer);
getter!(fmi2GetBoolean, Fmi2Boolean, get_boolean);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2GetString", |comp| {
            comp.strings.clear();
            let (vr, value) = (slice(vr, n), slice_mut(value, n));
            let mut r = Ok(());
            for (k, &v) in vr.iter().enumerate() {
                match comp.variable(v).and_then(|var| get_string(comp, var)) {
                    Ok(x) => value[k] = x,
                    Err(e) => {
                        r = Err(e);
                        break;
                    }
                }
            }
            comp.report("fmi2GetString", r)
        })
    }
}

macro_rules! setter {
    ($fn:ident, $t:ty, $set:expr) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fn(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            n: usize,
            value: *const $t,
        ) -> Fmi2Status {
            unsafe {
                with(c, stringify!($fn), |comp| {
                    let (vr, value) = (slice(vr, n), slice(value, n));
                    let mut r = Ok(());
                    for (k, &v) in vr.iter().enumerate() {
                        let done = comp.variable(v).and_then(|var| {
                            comp.check_settable(var)?;
                            $set(var, &mut comp.instance, value[k])?;
                            if var.causality == Causality::Parameter {
                                comp.instance.parameters_changed();
                            }
                            Ok(())
                        });
                        if let Err(e) = done {
                            r = Err(e);
                            break;
                        }
                    }
                    comp.report(stringify!($fn), r)
                })
            }
        }
    };
}

setter!(
    fmi2SetReal,
    Fmi2Real,
    |v: &Variable, i: &mut Instance, x: f64| v.set_real(i, x)
);
setter!(
    fmi2SetInteger,
    Fmi2Integer,
    |v: &Variable, i: &mut Instance, x: c_int| v.set_integer(i, x)
);
setter!(
    fmi2SetBoolean,
    Fmi2Boolean,
    |v: &Variable, i: &mut Instance, x: c_int| v.set_boolean(i, x != 0)
);
setter!(
    fmi2SetString,
    Fmi2String,
    |v: &Variable, i: &mut Instance, x: Fmi2String| {
        // A NUL-terminated string from the importer (the macro's block is unsafe).
        v.set_string(i, string(x))
    }
);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2State) -> Fmi2Status {
    unsafe {
        with(c, "fmi2GetFMUstate", |comp| {
            if state.is_null() {
                return comp.report("fmi2GetFMUstate", Err("FMUstate is a null pointer".into()));
            }
            match comp.instance.snapshot() {
                Ok(copy) => {
                    // The standard's rule: a non-null *state is reused (overwritten).
                    // SAFETY: `*state` is null or a state this library made.
                    if !(*state).is_null() {
                        drop(Box::from_raw(*state as *mut Instance));
                    }
                    *state = Box::into_raw(Box::new(copy)) as Fmi2State;
                    Fmi2Status::Ok
                }
                Err(e) => comp.report("fmi2GetFMUstate", Err(e.to_string())),
            }
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2State) -> Fmi2Status {
    unsafe {
        with(c, "fmi2SetFMUstate", |comp| {
            if state.is_null() {
                return comp.report("fmi2SetFMUstate", Err("FMUstate is a null pointer".into()));
            }
            // SAFETY: a state fmi2GetFMUstate made and the importer has not freed.
            let saved = &*(state as *const Instance);
            if saved.kind != comp.instance.kind {
                return comp.report("fmi2SetFMUstate", Err("the state is another FMU's".into()));
            }
            match saved.snapshot() {
                Ok(copy) => {
                    comp.instance = copy;
                    comp.failed = false;
                    Fmi2Status::Ok
                }
                Err(e) => comp.report("fmi2SetFMUstate", Err(e.to_string())),
            }
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: Fmi2Component, state: *mut Fmi2State) -> Fmi2Status {
    unsafe {
        with(c, "fmi2FreeFMUstate", |_| {
            if !state.is_null() && !(*state).is_null() {
                // SAFETY: a state fmi2GetFMUstate made, freed once.
                drop(Box::from_raw(*state as *mut Instance));
                *state = std::ptr::null_mut();
            }
            Fmi2Status::Ok
        })
    }
}

/// The functions this FMU does not provide, as its model description says: each returns
/// `fmi2Error` with the reason logged (importers bind every function at load).
macro_rules! unsupported {
    ($fn:ident ( $($arg:ident : $t:ty),* ), $why:literal) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fn(c: Fmi2Component, $($arg: $t),*) -> Fmi2Status {
            $(let _ = $arg;)*
            unsafe { with(c, stringify!($fn), |comp| comp.report(stringify!($fn), Err($why.into()))) }
        }
    };
}

unsupported!(fmi2SerializedFMUstateSize(state: Fmi2State, size: *mut usize), "not supported (canSerializeFMUstate=\"false\")");
unsupported!(fmi2SerializeFMUstate(state: Fmi2State, bytes: *mut c_char, size: usize), "not supported (canSerializeFMUstate=\"false\")");
unsupported!(fmi2DeSerializeFMUstate(bytes: *const c_char, size: usize, state: *mut Fmi2State), "not supported (canSerializeFMUstate=\"false\")");
unsupported!(fmi2GetDirectionalDerivative(u: *const Fmi2ValueReference, nu: usize, z: *const Fmi2ValueReference, nz: usize, dv: *const Fmi2Real, dz: *mut Fmi2Real), "not supported (providesDirectionalDerivative=\"false\")");
unsupported!(fmi2SetRealInputDerivatives(vr: *const Fmi2ValueReference, n: usize, order: *const Fmi2Integer, value: *const Fmi2Real), "not supported (canInterpolateInputs=\"false\")");
unsupported!(fmi2GetRealOutputDerivatives(vr: *const Fmi2ValueReference, n: usize, order: *const Fmi2Integer, value: *mut Fmi2Real), "not supported (maxOutputDerivativeOrder=\"0\")");
unsupported!(fmi2CancelStep(), "not supported: steps are synchronous");
unsupported!(fmi2GetStatus(kind: c_int, value: *mut Fmi2Status), "not supported: steps are synchronous");
unsupported!(fmi2GetRealStatus(kind: c_int, value: *mut Fmi2Real), "not supported: steps are synchronous");
unsupported!(fmi2GetIntegerStatus(kind: c_int, value: *mut Fmi2Integer), "not supported: steps are synchronous");
unsupported!(fmi2GetBooleanStatus(kind: c_int, value: *mut Fmi2Boolean), "not supported: steps are synchronous");
unsupported!(fmi2GetStringStatus(kind: c_int, value: *mut Fmi2String), "not supported: steps are synchronous");

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    current_communication_point: Fmi2Real,
    communication_step_size: Fmi2Real,
    _no_set_fmu_state_prior: Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        with(c, "fmi2DoStep", |comp| {
            if comp.failed {
                return comp.report(
                    "fmi2DoStep",
                    Err("an earlier step failed: reset the FMU or restore a state".into()),
                );
            }
            // A refused step leaves the state as it was; a failed one (the run's own
            // error: a diverged step, a refused input) ends the run.
            let steps = comp
                .instance
                .check_step(current_communication_point, communication_step_size);
            let r = match steps {
                Err(e) => Err(e.to_string()),
                Ok(n) => comp.instance.step(n).map_err(|e| {
                    comp.failed = true;
                    e.to_string()
                }),
            };
            comp.report("fmi2DoStep", r)
        })
    }
}
