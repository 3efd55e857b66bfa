//! The FMUs' variables as one Markdown table for docs/fmu.md, from their declaration
//! ([`crate::variables`]): each variable once, with what it is in each FMU.

use crate::kind::Kind;
use crate::variables::{variables, Causality, Variable};

fn role(v: Option<&Variable>) -> &'static str {
    match v.map(|v| v.causality) {
        None => "",
        Some(Causality::Parameter) => "parameter",
        Some(Causality::Input) => "input",
        Some(Causality::Output) => "output",
    }
}

/// The table: name, unit, its role in the plant, the controller and the whole twin, and
/// its description.
pub fn variables_table() -> String {
    let order = [Kind::Twin, Kind::Plant, Kind::Controller];
    let mut names: Vec<&str> = Vec::new();
    for kind in order {
        for v in variables(kind) {
            if !names.contains(&v.name.as_str()) {
                names.push(&v.name);
            }
        }
    }
    let mut t = String::from(
        "| variable | unit | gangway-plant | gangway-controller | gangway | description |\n\
         |---|---|---|---|---|---|\n",
    );
    for name in names {
        let find = |k: Kind| variables(k).iter().find(|v| v.name == name);
        let any = order.iter().find_map(|&k| find(k)).expect("listed");
        t.push_str(&format!(
            "| `{name}` | {} | {} | {} | {} | {} |\n",
            any.unit.unwrap_or(""),
            role(find(Kind::Plant)),
            role(find(Kind::Controller)),
            role(find(Kind::Twin)),
            any.description.replace('|', "\\|"),
        ));
    }
    t
}
