//! The plot groups a recording may hold, and which of them at what rate (a scenario's
//! `[record] plots_hz` and `groups`). Here, not in `recording`, so that a build without
//! rerun still checks a scenario's `[record]`.

/// Every plot group's path, for checking a scenario's `[record] groups` (a test holds it to
/// what the recorder plots).
pub const GROUP_PATHS: &[&str] = &[
    "pressures/slew",
    "valves/slew",
    "flows/slew",
    "voids/slew",
    "pressures/luffing",
    "valves/luffing",
    "flows/luffing",
    "voids/luffing",
    "pressures/telescope",
    "valves/telescope",
    "flows/telescope",
    "voids/telescope",
    "joints/angles",
    "joints/rates",
    "joints/telescope",
    "forces/slew",
    "forces/luff",
    "forces/telescope",
    "forces/contact",
    "vessel/translation",
    "vessel/rotation",
    "brakes",
    "control/mode",
    "control/tip_error",
    "control/bumper",
    "control/alarms",
    "control/commands",
    "control/parts_slew",
    "control/parts_luff",
    "control/parts_telescope",
];

/// Which plots a recording holds, and at what rate.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PlotOptions {
    /// Plant steps per interval: 1 records every step; n > 1 keeps each signal's minimum
    /// and maximum of every n steps, as two rows (the one that came first, first), so that
    /// a peak between samples is kept.
    pub every_steps: usize,
    /// The groups to record, by path or path prefix (`pressures`, `joints/angles`); None:
    /// all.
    pub groups: Option<Vec<String>>,
}

impl PlotOptions {
    /// Every step, every group.
    pub fn full() -> PlotOptions {
        PlotOptions {
            every_steps: 1,
            groups: None,
        }
    }

    /// Whether `path` is recorded.
    pub fn selects(&self, path: &str) -> bool {
        self.groups
            .as_ref()
            .is_none_or(|gs| gs.iter().any(|g| PlotOptions::matches(g, path)))
    }

    /// Whether the group name `wanted` (a path or a prefix of whole segments) names `path`.
    pub fn matches(wanted: &str, path: &str) -> bool {
        path == wanted
            || path
                .strip_prefix(wanted)
                .is_some_and(|rest| rest.starts_with('/'))
    }
}
