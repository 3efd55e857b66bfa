//! `modelDescription.xml`, generated from the variables' one declaration
//! ([`crate::variables`]): start values read from a fresh instance, so that the FMU's
//! built-in defaults are the description's starts (neither FMPy nor libcosim applies them
//! by itself).

use std::fmt::Write;

use crate::instance::Instance;
use crate::kind::Kind;
use crate::variables::{variables, Causality, Value};

/// The default experiment: the shipped scenario's own length would do, but a co-simulation
/// picks its own; 10 s at the plant step.
pub const DEFAULT_STOP_S: f64 = 10.0;

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The SI base units of each unit used (kg, m, s, rad).
fn base_unit(unit: &str) -> &'static str {
    match unit {
        "m" => r#"m="1""#,
        "rad" => r#"rad="1""#,
        "Pa" => r#"kg="1" m="-1" s="-2""#,
        "N" => r#"kg="1" m="1" s="-2""#,
        "m/s" => r#"m="1" s="-1""#,
        "rad/s" => r#"rad="1" s="-1""#,
        "s" => r#"s="1""#,
        _ => "",
    }
}

/// A Real's start value as XML writes it: Rust's shortest round-trip form.
fn real(v: f64) -> String {
    format!("{v:?}")
}

/// The model description of `kind`, with `step_s` as the default experiment's step.
pub fn model_description(kind: Kind, step_s: f64) -> String {
    let vars = variables(kind);
    let fresh = Instance::new(kind, None);
    let mut x = String::new();
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{}" description="{}" generationTool="gangway-fmu {}" variableNamingConvention="flat" numberOfEventIndicators="0">"#,
        kind.model_name(),
        kind.guid(),
        escape(kind.description()),
        env!("CARGO_PKG_VERSION"),
    );
    let _ = writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="false" providesDirectionalDerivative="false"/>"#,
        kind.model_identifier()
    );
    let mut units: Vec<&str> = vars.iter().filter_map(|v| v.unit).collect();
    units.sort_unstable();
    units.dedup();
    let _ = writeln!(x, "  <UnitDefinitions>");
    for u in &units {
        let _ = writeln!(
            x,
            r#"    <Unit name="{u}"><BaseUnit {}/></Unit>"#,
            base_unit(u)
        );
    }
    let _ = writeln!(x, "  </UnitDefinitions>");
    let _ = writeln!(
        x,
        r#"  <DefaultExperiment startTime="0.0" stopTime="{}" stepSize="{}"/>"#,
        real(DEFAULT_STOP_S),
        real(step_s)
    );
    let _ = writeln!(x, "  <ModelVariables>");
    for (vr, v) in vars.iter().enumerate() {
        let variability = match v.causality {
            Causality::Parameter => "fixed",
            _ if v.discrete => "discrete",
            _ => "continuous",
        };
        let initial = match v.causality {
            Causality::Parameter => r#" initial="exact""#,
            Causality::Output => r#" initial="calculated""#,
            Causality::Input => "",
        };
        let _ = writeln!(
            x,
            r#"    <ScalarVariable name="{}" valueReference="{vr}" causality="{}" variability="{variability}"{initial} description="{}">"#,
            v.name,
            v.causality.name(),
            escape(&v.description),
        );
        let start = if v.causality == Causality::Output {
            String::new()
        } else {
            match v.get(&fresh) {
                Value::Real(r) => format!(r#" start="{}""#, real(r)),
                Value::Integer(n) => format!(r#" start="{n}""#),
                Value::Boolean(b) => format!(r#" start="{b}""#),
                Value::String(s) => format!(r#" start="{}""#, escape(&s)),
            }
        };
        let unit = v
            .unit
            .map(|u| format!(r#" unit="{u}""#))
            .unwrap_or_default();
        let _ = writeln!(x, "      <{}{start}{unit}/>", v.access.type_name());
        let _ = writeln!(x, "    </ScalarVariable>");
    }
    let _ = writeln!(x, "  </ModelVariables>");
    let _ = writeln!(x, "  <ModelStructure>");
    let outputs: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i + 1)
        .collect();
    // No output depends on an input within a step: a co-simulation step is sampled after
    // the inputs have acted through at least one tick.
    let _ = writeln!(x, "    <Outputs>");
    for i in &outputs {
        let _ = writeln!(x, r#"      <Unknown index="{i}" dependencies=""/>"#);
    }
    let _ = writeln!(x, "    </Outputs>");
    let _ = writeln!(x, "    <InitialUnknowns>");
    for i in &outputs {
        let _ = writeln!(x, r#"      <Unknown index="{i}" dependencies=""/>"#);
    }
    let _ = writeln!(x, "    </InitialUnknowns>");
    let _ = writeln!(x, "  </ModelStructure>");
    let _ = writeln!(x, "</fmiModelDescription>");
    x
}
