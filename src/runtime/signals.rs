//! The plotted signals of a plant step, named and in plot units: the recording's plot groups
//! (`crate::recording`) and the Python package's arrays read the same list.

use crate::base::axis::Axis;
use crate::control::CommandFrame;
use crate::sim::simulation::Outputs;
use hydraulics::circuit::Quantity;

/// One plot group: a recording's entity, whose series are instances of one `Scalars` row.
#[derive(Debug, Clone, PartialEq)]
pub struct Group {
    /// Entity path below the root, e.g. `pressures/luffing`.
    pub path: String,
    /// Series names with their unit, e.g. `actuator_a_bar`, in instance order.
    pub series: Vec<String>,
}

/// How a circuit's quantity is plotted: its group, the suffix of its SI name and of its
/// plotted series' name, and the conversion into the plot's unit.
struct Plot {
    group: &'static str,
    si_suffix: &'static str,
    plot_suffix: &'static str,
    from_si: fn(f64) -> f64,
}

#[inline]
fn plot_of(quantity: Quantity) -> Plot {
    match quantity {
        Quantity::Pressure => Plot {
            group: "pressures",
            si_suffix: "_pressure_pa",
            plot_suffix: "_bar",
            from_si: |pa| pa / 1e5,
        },
        Quantity::Void => Plot {
            group: "voids",
            si_suffix: "_void_m3",
            plot_suffix: "_void_l",
            from_si: |m3| m3 * 1e3,
        },
        Quantity::Flow => Plot {
            group: "flows",
            si_suffix: "_m3_s",
            plot_suffix: "_l_min",
            from_si: |m3_s| m3_s * 60_000.0,
        },
        Quantity::Valve => Plot {
            group: "valves",
            si_suffix: "",
            plot_suffix: "",
            from_si: |v| v,
        },
    }
}

/// A signal's name, cheap to pass at every step: its group's path and its series are
/// formatted only when asked for.
#[derive(Debug, Clone, Copy)]
pub enum Name {
    /// A circuit's signal: `<quantity's group>/<circuit>`, the series from its SI name.
    Circuit {
        circuit: &'static str,
        quantity: Quantity,
        name: &'static str,
    },
    /// A fixed group and series.
    Fixed {
        group: &'static str,
        series: &'static str,
    },
    /// An axis's: `<group>`, series `<axis>_<suffix>` (`control/commands`).
    AxisSeries {
        group: &'static str,
        axis: Axis,
        suffix: &'static str,
    },
    /// An axis's group, `<prefix><axis>`, with a fixed series (`control/parts_<axis>`).
    AxisGroup {
        prefix: &'static str,
        axis: Axis,
        series: &'static str,
    },
}

impl Name {
    /// The group's entity path below the root, e.g. `pressures/luffing`.
    pub fn group(&self) -> String {
        match *self {
            Name::Circuit {
                circuit, quantity, ..
            } => format!("{}/{circuit}", plot_of(quantity).group),
            Name::Fixed { group, .. } | Name::AxisSeries { group, .. } => group.to_string(),
            Name::AxisGroup { prefix, axis, .. } => format!("{prefix}{}", axis.name()),
        }
    }

    /// The series' name with its plot unit, e.g. `actuator_a_bar`.
    pub fn series(&self) -> String {
        match *self {
            Name::Circuit { quantity, name, .. } => {
                let plot = plot_of(quantity);
                let base = name.strip_suffix(plot.si_suffix).unwrap_or(name);
                format!("{base}{}", plot.plot_suffix)
            }
            Name::Fixed { series, .. } | Name::AxisGroup { series, .. } => series.to_string(),
            Name::AxisSeries { axis, suffix, .. } => format!("{}_{suffix}", axis.name()),
        }
    }
}

/// Calls `f(name, value)` for every plotted signal of the step, in a fixed order and in plot
/// units, with the control system's when `control` holds its commands.
pub fn for_each(s: &Outputs, control: Option<&CommandFrame>, mut f: impl FnMut(Name, f64)) {
    for axis in Axis::ALL {
        let circuit = axis.circuit();
        s.circuit(axis).for_each_signal(|name, quantity, v| {
            let v = (plot_of(quantity).from_si)(v);
            let name = Name::Circuit {
                circuit,
                quantity,
                name,
            };
            f(name, v);
        });
    }
    let j = s.joints;
    let q = &j.positions;
    let e = &s.efforts;
    let d = &s.vessel.dofs;
    let bit = |b: bool| if b { 1.0 } else { 0.0 };
    let fixed: [(&str, &str, f64); 21] = [
        (
            "joints/angles",
            "slew_angle_deg",
            q.slew_angle_rad.to_degrees(),
        ),
        (
            "joints/angles",
            "luff_angle_deg",
            q.luff_angle_rad.to_degrees(),
        ),
        (
            "joints/rates",
            "slew_rate_deg_s",
            j.velocities[0].to_degrees(),
        ),
        (
            "joints/rates",
            "luff_rate_deg_s",
            j.velocities[1].to_degrees(),
        ),
        ("joints/telescope", "extension_m", q.telescope_extension_m),
        ("joints/telescope", "speed_m_s", j.velocities[2]),
        (
            "forces/slew",
            "slew_torque_knm",
            e.slew.pressure_effort / 1e3,
        ),
        (
            "forces/luff",
            "cylinder_force_kn",
            e.luff.pressure_effort / 1e3,
        ),
        (
            "forces/telescope",
            "telescope_force_kn",
            e.telescope.pressure_effort / 1e3,
        ),
        (
            "forces/contact",
            "contact_force_kn",
            s.contact.force_n.norm() / 1e3,
        ),
        (
            "forces/contact",
            "load_cell_kn",
            s.contact.load_cell_force_n / 1e3,
        ),
        (
            "forces/contact",
            "friction_kn",
            s.contact.friction_n.norm() / 1e3,
        ),
        ("vessel/translation", "surge_m", d[0]),
        ("vessel/translation", "sway_m", d[1]),
        ("vessel/translation", "heave_m", d[2]),
        ("vessel/rotation", "roll_deg", d[3].to_degrees()),
        ("vessel/rotation", "pitch_deg", d[4].to_degrees()),
        ("vessel/rotation", "yaw_deg", d[5].to_degrees()),
        ("brakes", "slew_engaged", bit(s.brakes_engaged.slew)),
        (
            "brakes",
            "telescope_engaged",
            bit(s.brakes_engaged.telescope),
        ),
        ("brakes", "telescope_jammed", bit(s.jammed.telescope)),
    ];
    for (group, series, v) in fixed {
        f(Name::Fixed { group, series }, v);
    }
    if let Some(c) = control {
        control_signals(s, c, &mut f);
    }
}

/// The control system's signals: its mode, the hover error (eq. 2.34, against the plant's
/// true tip), the contact force against its setpoint, the commands and their parts. NaN
/// where the controller has none (no setpoint outside AMC, no force setpoint outside bumper).
fn control_signals(s: &Outputs, c: &CommandFrame, f: &mut impl FnMut(Name, f64)) {
    let status = c.status;
    let mode = status.map_or(f64::NAN, |st| st.mode as u8 as f64);
    let error_mm = crate::runtime::hover::hover_error_m(s, c).map_or(f64::NAN, |e| e * 1e3);
    let force_setpoint_kn = status
        .and_then(|st| st.force_setpoint_n)
        .map_or(f64::NAN, |v| v / 1e3);
    let fixed: [(&str, &str, f64); 5] = [
        (
            "control/mode",
            "mode_manual0_amc1_bumper2_disconnect3_safe4_park5",
            mode,
        ),
        ("control/tip_error", "tip_error_mm", error_mm),
        (
            "control/bumper",
            "load_cell_kn",
            s.contact.load_cell_force_n / 1e3,
        ),
        ("control/bumper", "force_setpoint_kn", force_setpoint_kn),
        ("control/alarms", "alarm_word", f64::from(c.alarms)),
    ];
    for (group, series, v) in fixed {
        f(Name::Fixed { group, series }, v);
    }
    for axis in Axis::ALL {
        let name = Name::AxisSeries {
            group: "control/commands",
            axis,
            suffix: "valve",
        };
        f(name, c.valves[axis]);
    }
    for a in Axis::ALL {
        let p = status.map(|st| st.parts[a]);
        let part =
            |v: fn(&crate::control::status::CommandParts) -> f64| p.as_ref().map_or(f64::NAN, v);
        for (series, v) in [
            ("proportional", part(|p| p.proportional)),
            ("feed_forward", part(|p| p.feed_forward)),
            ("pressure_feedback", part(|p| p.pressure_feedback)),
            ("deadband", part(|p| p.deadband)),
        ] {
            let name = Name::AxisGroup {
                prefix: "control/parts_",
                axis: a,
                series,
            };
            f(name, v);
        }
    }
}

/// The groups of `s`, in order: consecutive signals with the same group path form one.
pub fn groups(s: &Outputs, control: Option<&CommandFrame>) -> Vec<Group> {
    let mut groups: Vec<Group> = Vec::new();
    for_each(s, control, |name, _| {
        let path = name.group();
        match groups.last_mut() {
            Some(g) if g.path == path => g.series.push(name.series()),
            _ => groups.push(Group {
                path,
                series: vec![name.series()],
            }),
        }
    });
    groups
}
