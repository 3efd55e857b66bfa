//! Unit conversions at the edges (command line, reports, plots). SI inside. The
//! parameter files' units are declared with their parameters
//! ([`hydraulics::parameters::Unit`]).

pub fn pa_to_bar(pa: f64) -> f64 {
    pa / 1.0e5
}
