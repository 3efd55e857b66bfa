//! What is done with runs: a scenario's run and its summary, the cross-check of the two
//! backends, the static settling, the pressure-feedback cases, fig. 4.4's differentiation,
//! sizing, the inertia report and the operability study.

pub mod component_rates;
pub mod control_summary;
pub mod crosscheck;
pub mod differentiation;
pub mod hil;
pub mod inertia_report;
pub mod operability;
pub mod pose;
pub mod pressure_feedback;
pub mod run;
pub mod sizing;
pub mod static_report;
pub mod tune;
