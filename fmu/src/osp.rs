//! The Open Simulation Platform's system structure (`OspSystemStructure.xml`): the plant
//! FMU and the controller FMU, each controller input fed by the plant output of the same
//! name and each plant input by the controller output of the same name, both at the plant
//! step. The connections are derived from the variables' declaration, so the shipped file
//! (`deploy/osp/OspSystemStructure.xml`) is what this writes (fmu/tests/fmu.rs checks it).
//!
//! The plant runs its scenario's own sea (`operation-normal`'s normal waves); the
//! controller's operator holds the AMC button from the start.

use std::fmt::Write;

use crate::kind::Kind;
use crate::variables::{variables, Causality, Variable};

/// libcosim's base step and both simulators' step: the plant step, in s.
pub const BASE_STEP_S: f64 = 0.002;

/// Each (from, to) pair of variable names: outputs of one FMU into the inputs of the other.
fn connections(from: Kind, to: Kind) -> Vec<&'static Variable> {
    let outputs = variables(from);
    variables(to)
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .filter(|v| {
            outputs
                .iter()
                .any(|o| o.causality == Causality::Output && o.name == v.name)
        })
        .collect()
}

/// The system structure, with the FMUs beside it; `controller_overrides` ("" for none)
/// is the controller's `overrides` parameter.
pub fn system_structure(controller_overrides: &str) -> String {
    let mut x = String::new();
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        // No "--" inside an XML comment (libcosim's validator refuses the file).
        "<!-- Written by gangway-fmu beside the FMUs (fmu/src/osp.rs): the plant and the \
         controller, each input fed by the other's output of the same name. -->"
    );
    let _ = writeln!(
        x,
        r#"<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">"#
    );
    let _ = writeln!(x, "  <StartTime>0.0</StartTime>");
    let _ = writeln!(x, "  <BaseStepSize>{BASE_STEP_S}</BaseStepSize>");
    let _ = writeln!(x, "  <Algorithm>fixedStep</Algorithm>");
    let _ = writeln!(x, "  <Simulators>");
    let scenario = ("scenario", "String", "operation-normal".to_string());
    let mut controller = vec![scenario.clone(), ("buttons", "Integer", "1".to_string())];
    if !controller_overrides.is_empty() {
        controller.push(("overrides", "String", controller_overrides.to_string()));
    }
    for (name, kind, initial) in [
        ("plant", Kind::Plant, vec![scenario]),
        ("controller", Kind::Controller, controller),
    ] {
        let _ = writeln!(
            x,
            r#"    <Simulator name="{name}" source="{}" stepSize="{BASE_STEP_S}">"#,
            kind.file_name()
        );
        let _ = writeln!(x, "      <InitialValues>");
        for (variable, type_name, value) in initial {
            let _ = writeln!(
                x,
                r#"        <InitialValue variable="{variable}"><{type_name} value="{value}"/></InitialValue>"#
            );
        }
        let _ = writeln!(x, "      </InitialValues>");
        let _ = writeln!(x, "    </Simulator>");
    }
    let _ = writeln!(x, "  </Simulators>");
    let _ = writeln!(x, "  <Connections>");
    for (from, to, a, b) in [
        (Kind::Plant, Kind::Controller, "plant", "controller"),
        (Kind::Controller, Kind::Plant, "controller", "plant"),
    ] {
        for v in connections(from, to) {
            let _ = writeln!(
                x,
                r#"    <VariableConnection><Variable simulator="{a}" name="{}"/><Variable simulator="{b}" name="{}"/></VariableConnection>"#,
                v.name, v.name
            );
        }
    }
    let _ = writeln!(x, "  </Connections>");
    let _ = writeln!(x, "</OspSystemStructure>");
    x
}
