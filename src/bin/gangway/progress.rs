//! A progress bar on stderr, in simulated seconds, as a sink (hidden when stderr is not a
//! terminal).

use gangway::runtime::runner::{Flow, Sink};
use gangway::sim::simulation::Outputs;
use gangway::Result;

pub struct Progress {
    bar: indicatif::ProgressBar,
    /// The position last shown: the bar is told only when it moves (it reads the clock).
    position: u64,
}

impl Progress {
    /// A bar for `duration_s` of simulated time, labelled `name`.
    pub fn new(name: &str, duration_s: f64) -> Progress {
        let b = indicatif::ProgressBar::new((duration_s * 10.0).round() as u64);
        // Positions count tenths of a simulated second.
        let sim = |st: &indicatif::ProgressState, w: &mut dyn std::fmt::Write| {
            let _ = write!(w, "{:.1}", st.pos() as f64 / 10.0);
        };
        let total = |st: &indicatif::ProgressState, w: &mut dyn std::fmt::Write| {
            let _ = write!(w, "{:.1}", st.len().unwrap_or(0) as f64 / 10.0);
        };
        let rtf = |st: &indicatif::ProgressState, w: &mut dyn std::fmt::Write| {
            let _ = write!(w, "{:.0}", st.per_sec() / 10.0);
        };
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{spinner} {msg} [{bar:40}] {sim}/{total} s simulated, {rtf}x real time, eta {eta}",
            )
            .expect("a valid template")
            .with_key("sim", sim)
            .with_key("total", total)
            .with_key("rtf", rtf)
            .progress_chars("=> "),
        );
        b.set_message(name.to_string());
        Progress {
            bar: b,
            position: 0,
        }
    }
}

impl Sink for Progress {
    fn observe(&mut self, out: &Outputs) -> Result<Flow> {
        let position = (out.time_s * 10.0) as u64;
        if position != self.position {
            self.position = position;
            self.bar.set_position(position);
        }
        Ok(Flow::Continue)
    }

    fn finish(&mut self) -> Result<()> {
        self.bar.finish_and_clear();
        Ok(())
    }
}
