//! The `gangway` command line. Bad input gets one line on stderr and exit code 2.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, CommandFactory, FromArgMatches, Parser, Subcommand};

use gangway::crosscheck::{cross_check, CrossCheck};
use gangway::inertia_report::{inertia_report, InertiaReport};
use gangway::plant::Backend;
use gangway::recording::{self, Live, Recorder};
use gangway::scenario::Scenario;
use gangway::sizing::{size, Sizing};
use gangway::static_report::{settle, StaticReport};
use gangway::{Error, JointPositions, Model, Result};

#[derive(Parser)]
#[command(
    name = "gangway",
    version,
    about = "Digital twin of a 3D motion-compensated offshore gangway"
)]
struct Cli {
    /// Folder holding gangway.urdf and gangway.toml (default: the model compiled in).
    #[arg(long, global = true, value_name = "DIR")]
    model: Option<PathBuf>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Table 3.4: pressure and speed of each axis from the sizing method of appendix D.
    Sizing {
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Joint-space mass matrix and gravity load at a pose, beside the spec's hand model.
    Inertia(InertiaArgs),
    /// Run a scenario and record it to a rerun .rrd file (the main job).
    Run(RunArgs),
    /// Real-time factor of each backend on 60 s of severe waves, with and without recording.
    Bench {
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Settle at a pose with the valves centred; print the steady pressures and joint loads.
    Static(StaticArgs),
    /// Run a scenario on both backends with identical inputs; report where they differ.
    Crosscheck {
        /// A shipped scenario or a scenario file.
        #[arg(long, default_value = "luff-step")]
        scenario: String,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
        /// Record both backends into this .rrd, under `multibody/` and `equivalent/`, with
        /// plots that overlay them.
        #[arg(long, value_name = "FILE")]
        out: Option<PathBuf>,
    },
}

#[derive(Args)]
struct RunArgs {
    /// A shipped scenario or a scenario file.
    #[arg(long)]
    scenario: String,
    /// Recording to write (default: <scenario>.rrd in the current folder).
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// Do not record.
    #[arg(long, conflicts_with = "out")]
    no_record: bool,
    /// Write the summary as JSON to this file.
    #[arg(long, value_name = "FILE")]
    summary: Option<PathBuf>,
    /// Override the scenario's backend.
    #[arg(long, value_enum)]
    dynamics: Option<Backend>,
    /// Override the static heel, in degrees.
    #[arg(long, allow_hyphen_values = true)]
    heel_deg: Option<f64>,
    /// Override the vessel motion: calm, normal, severe or local.
    #[arg(long)]
    sea: Option<String>,
    /// Override the duration, in s.
    #[arg(long, allow_hyphen_values = true)]
    duration: Option<f64>,
    /// Also stream to a rerun viewer started for this run.
    #[arg(long)]
    spawn: bool,
    /// Also stream to a running rerun viewer at this URL (rerun+http://127.0.0.1:9876/proxy).
    #[arg(long, value_name = "URL", conflicts_with = "spawn")]
    connect: Option<String>,
    /// Pace simulated time to wall time and count missed deadlines.
    #[arg(long)]
    realtime: bool,
}

#[derive(Args)]
struct StaticArgs {
    #[command(flatten)]
    pose: PoseArgs,
    /// Which mechanics.
    #[arg(long, value_enum, default_value = "multibody")]
    dynamics: Backend,
    /// Put the turbine in (the gangway is alone by default); the JSON then has the contact
    /// force.
    #[arg(long)]
    turbine: bool,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(Args)]
struct PoseArgs {
    /// Slew angle, in degrees.
    #[arg(long, allow_hyphen_values = true, default_value_t = 0.0)]
    slew_deg: f64,
    /// Luff (boom) angle, positive = tip up, in degrees.
    #[arg(long, allow_hyphen_values = true, default_value_t = 0.0)]
    luff_deg: f64,
    /// Telescope extension, in m.
    #[arg(long, allow_hyphen_values = true, default_value_t = 0.0)]
    tele_m: f64,
    /// Vessel heel (roll, positive = starboard down), in degrees.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    heel_deg: f64,
    /// Vessel trim (pitch, positive = bow down), in degrees.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    trim_deg: f64,
}

impl PoseArgs {
    /// The pose and heel/trim in SI, checked against the URDF limits.
    fn checked(&self, model: &Model) -> Result<(JointPositions, f64, f64)> {
        let q = JointPositions::new(
            self.slew_deg.to_radians(),
            self.luff_deg.to_radians(),
            self.tele_m,
        );
        let deg = 180.0 / std::f64::consts::PI;
        model.mechanism.check_limits(
            &q,
            [("--slew-deg", deg), ("--luff-deg", deg), ("--tele-m", 1.0)],
        )?;
        for (name, v) in [("--heel-deg", self.heel_deg), ("--trim-deg", self.trim_deg)] {
            if !v.is_finite() || v.abs() > 45.0 {
                return Err(Error::argument(
                    name,
                    v,
                    "must be a finite angle within [-45, 45]",
                ));
            }
        }
        Ok((q, self.heel_deg.to_radians(), self.trim_deg.to_radians()))
    }
}

#[derive(Args)]
struct InertiaArgs {
    #[command(flatten)]
    pose: PoseArgs,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

/// The command line, with the shipped scenarios listed from the embedded table, so that
/// the help cannot go stale.
fn command() -> clap::Command {
    let names = gangway::scenario::embedded_names().join(", ");
    let help = format!("A shipped scenario ({names}) or a scenario file");
    Cli::command()
        .mut_subcommand("run", |c| c.mut_arg("scenario", |a| a.help(help.clone())))
        .mut_subcommand("crosscheck", |c| {
            c.mut_arg("scenario", |a| a.help(help.clone()))
        })
}

fn main() -> ExitCode {
    let parsed = command()
        .try_get_matches()
        .and_then(|m| Cli::from_arg_matches(&m));
    let cli = match parsed {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => e.exit(), // --help, --version
        Err(e) => {
            // Clap's message, folded to its first line: "error: invalid value 'x' for '--y'…"
            let text = e.to_string();
            eprintln!("{}", text.lines().next().unwrap_or("error: bad arguments"));
            return ExitCode::from(2);
        }
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}

fn run(cli: Cli) -> Result<()> {
    let model = match &cli.model {
        Some(dir) => Model::load_dir(dir)?,
        None => Model::embedded()?,
    };
    match cli.command {
        Command::Sizing { json } => {
            let s = size(&model)?;
            if json {
                println!("{}", to_json(&s));
            } else {
                print_sizing(&s);
            }
        }
        Command::Inertia(a) => {
            let (q, heel, trim) = a.pose.checked(&model)?;
            let r = inertia_report(&model, &q, heel, trim)?;
            if a.json {
                println!("{}", to_json(&r));
            } else {
                print_inertia(&r);
            }
        }
        Command::Run(a) => run_scenario(&model, a)?,
        Command::Bench { json } => bench(&model, json)?,
        Command::Static(a) => {
            let (q, heel, trim) = a.pose.checked(&model)?;
            let r = settle(&model, a.dynamics, &q, heel, trim, a.turbine)?;
            if a.json {
                println!("{}", to_json(&r));
            } else {
                print_static(&r);
            }
        }
        Command::Crosscheck {
            scenario,
            json,
            out,
        } => {
            let scenario = Scenario::load(&model, &scenario)?;
            let r = match &out {
                None => cross_check(&model, &scenario, None)?,
                Some(path) => {
                    let roots = gangway::crosscheck::ROOTS;
                    let rec = recording::to_file("gangway-crosscheck", path, &roots)?;
                    let mut recorders = roots
                        .iter()
                        .map(|root| {
                            Recorder::new(
                                rec.clone(),
                                &model,
                                root,
                                scenario.transforms_hz,
                                recording::FILE_SEND_PERIOD_S,
                            )
                        })
                        .collect::<Result<Vec<_>>>()?;
                    let [mb, eq] = &mut recorders[..] else {
                        unreachable!("two roots")
                    };
                    cross_check(&model, &scenario, Some([mb, eq]))?
                }
            };
            if json {
                println!("{}", to_json(&r));
            } else {
                print_crosscheck(&r);
            }
        }
    }
    Ok(())
}

fn run_scenario(model: &Model, a: RunArgs) -> Result<()> {
    use std::sync::atomic::{AtomicBool, Ordering};
    use std::sync::Arc;
    let mut scenario = Scenario::load(model, &a.scenario)?;
    if let Some(b) = a.dynamics {
        scenario.backend = b;
    }
    if a.sea.is_some() || a.heel_deg.is_some() {
        scenario.override_vessel(model, a.sea.as_deref(), a.heel_deg)?;
    }
    if let Some(d) = a.duration {
        if !(d.is_finite() && d > 0.0 && d <= 86_400.0) {
            return Err(Error::argument(
                "--duration",
                d,
                "must be within (0, 86400] s",
            ));
        }
        scenario.duration_s = d;
    }
    // Created before the run, so a bad path fails before any work is done.
    let summary_file = a
        .summary
        .as_ref()
        .map(|path| {
            std::fs::File::create(path).map_err(|source| Error::Write {
                file: path.display().to_string(),
                source,
            })
        })
        .transpose()?;
    let stop = Arc::new(AtomicBool::new(false));
    {
        let stop = stop.clone();
        // The first Ctrl-C ends the run cleanly (recording finished, summary written); a
        // second one, for a run that does not stop, exits at once (the file stays readable
        // up to its last send).
        let _ = ctrlc::set_handler(move || {
            if stop.swap(true, Ordering::Relaxed) {
                std::process::exit(130);
            }
        });
    }
    // A file by default; with a live viewer, a file only when --out names one.
    let live = if a.spawn {
        Some(Live::Spawn)
    } else {
        a.connect.clone().map(Live::Connect)
    };
    let out = match (&a.out, &live) {
        _ if a.no_record => None,
        (Some(out), _) => Some(out.clone()),
        (None, None) => Some(PathBuf::from(format!("{}.rrd", scenario.name))),
        (None, Some(_)) => None,
    };
    let mut recorder = if out.is_some() || live.is_some() {
        let rec = recording::open("gangway", out.as_deref(), live.as_ref(), &[""])?;
        let period = if live.is_some() {
            recording::LIVE_SEND_PERIOD_S
        } else {
            recording::FILE_SEND_PERIOD_S
        };
        let recorder = Recorder::new(rec, model, "", scenario.transforms_hz, period)?;
        Some(if live.is_some() {
            recorder.with_live_viewer()
        } else {
            recorder
        })
    } else {
        None
    };
    let opts = gangway::run::RunOptions {
        recorder: recorder.as_mut(),
        realtime: a.realtime,
        progress: true,
        stop: &stop,
    };
    let summary = gangway::run::run(model, &scenario, opts)?;
    if let (Some(mut file), Some(path)) = (summary_file, &a.summary) {
        use std::io::Write;
        file.write_all(to_json(&summary).as_bytes())
            .map_err(|source| Error::Write {
                file: path.display().to_string(),
                source,
            })?;
    }
    let l = &summary.luffing;
    eprintln!(
        "{}: {:.1} s simulated in {:.2} s ({:.0}x real time, {}), luff A peak {:.1} bar mean {:.1} bar, peak contact {:.0} N{}{}",
        summary.scenario,
        summary.sim_time_s,
        summary.wall_time_s,
        summary.real_time_factor,
        summary.backend,
        l.port_a.peak_bar,
        l.port_a.mean_bar,
        summary.peak_contact_force_n,
        if summary.interrupted { ", interrupted" } else { "" },
        out.map(|out| format!(", recorded to {}", out.display())).unwrap_or_default(),
    );
    Ok(())
}

/// `gangway bench`: the severe-waves scenario (60 s, parked, all hydraulics on) per backend,
/// unrecorded and recorded to a temporary file.
fn bench(model: &Model, json: bool) -> Result<()> {
    use std::sync::atomic::AtomicBool;
    let stop = AtomicBool::new(false);
    let mut results = serde_json::Map::new();
    let mut scenario = Scenario::load(model, "severe-waves")?;
    scenario.duration_s = 60.0;
    for backend in [Backend::Multibody, Backend::Equivalent] {
        scenario.backend = backend;
        let mut walls = [0.0; 2];
        for recording in [false, true] {
            // Best of three: the least disturbed run.
            let mut best: Option<gangway::run::Summary> = None;
            for _ in 0..3 {
                let out = std::env::temp_dir().join(format!(
                    "gangway-bench-{}-{}.rrd",
                    backend.name(),
                    std::process::id()
                ));
                let mut recorder = if recording {
                    let rec = recording::to_file("gangway-bench", &out, &[""])?;
                    Some(Recorder::new(
                        rec,
                        model,
                        "",
                        scenario.transforms_hz,
                        recording::FILE_SEND_PERIOD_S,
                    )?)
                } else {
                    None
                };
                let opts = gangway::run::RunOptions {
                    recorder: recorder.as_mut(),
                    realtime: false,
                    progress: false,
                    stop: &stop,
                };
                let summary = gangway::run::run(model, &scenario, opts)?;
                drop(recorder);
                let _ = std::fs::remove_file(&out);
                if best
                    .as_ref()
                    .is_none_or(|b| summary.wall_time_s < b.wall_time_s)
                {
                    best = Some(summary);
                }
            }
            let summary = best.expect("three runs");
            let key = format!(
                "{}_rtf{}",
                backend.name(),
                if recording { "_recording" } else { "" }
            );
            if !json {
                println!(
                    "{key:28} {:8.0}x real time ({:.3} s for 60 s)",
                    summary.real_time_factor, summary.wall_time_s
                );
            }
            results.insert(key, summary.real_time_factor.into());
            walls[usize::from(recording)] = summary.wall_time_s;
        }
        // Recording's share of the recorded run's wall time.
        let overhead = 100.0 * (1.0 - walls[0] / walls[1]);
        if !json {
            println!(
                "{:28} {overhead:8.1} % of the recorded run",
                format!("{}_recording_overhead", backend.name())
            );
        }
        results.insert(
            format!("{}_recording_overhead_percent", backend.name()),
            overhead.into(),
        );
    }
    results.insert("duration_s".into(), 60.0.into());
    results.insert(
        "mechanics_step_s".into(),
        scenario.stepping.mechanics_step_s.into(),
    );
    results.insert(
        "hydraulic_substeps".into(),
        scenario.stepping.hydraulic_substeps.into(),
    );
    results.insert(
        "hydraulic_step_s".into(),
        scenario.stepping.hydraulic_step_s().into(),
    );
    if json {
        println!("{}", to_json(&results));
    }
    Ok(())
}

fn to_json<T: serde::Serialize>(value: &T) -> String {
    serde_json::to_string_pretty(value).expect("reports serialize")
}

fn print_sizing(s: &Sizing) {
    println!("Table 3.4 by the method of appendix D (spec values in brackets)");
    println!(
        "  slew       dp {:7.1} bar [244]  {:.4} rad/s [0.113]  {:.3} m/s [2.27]",
        s.slew.delta_p_bar, s.slew.angular_speed_rad_s, s.slew.linear_speed_m_s
    );
    println!(
        "  luffing    dp {:7.1} bar [235]  {:.4} rad/s [0.106]  {:.3} m/s [2.12]",
        s.luffing.delta_p_bar, s.luffing.angular_speed_rad_s, s.luffing.linear_speed_m_s
    );
    println!(
        "  telescope  dp {:7.1} bar [235]                      {:.3} m/s [2.15]",
        s.telescope.delta_p_bar, s.telescope.linear_speed_m_s
    );
    let a = &s.assumptions;
    println!("Assumptions (appendix D is partial; section 3.1.3):");
    println!(
        "  tip speed {} m/s per axis, ramp {} s -> {} m/s2; heel {} deg; daf {}; g {} m/s2",
        a.tip_speed_m_s,
        a.ramp_time_s,
        a.tip_acceleration_m_s2,
        a.heel_deg,
        a.dynamic_amplification_factor,
        a.gravity_m_s2
    );
    println!(
        "  tip load (x, y, z) = ({}, {}, {}) N at max radius {:.3} m (min {:.3} m)",
        a.tip_load_n[0], a.tip_load_n[1], a.tip_load_n[2], a.max_radius_m, a.min_radius_m
    );
    println!(
        "  joint speeds {:.5?} and accelerations {:.5?} at the {} pose",
        a.joint_speeds_for_tip_speed, a.joint_accelerations, a.joint_speed_pose
    );
    println!(
        "  slew inertia {:.0} kg m2, luff inertia {:.0} kg m2 (telescope extended)",
        a.slew_inertia_kgm2, a.luff_inertia_kgm2
    );
    println!("  levers: boom {:.3} m / telescope {:.3} m from the slew axis, {:.3} / {:.3} m from the luff pivot",
        a.boom_lever_from_slew_axis_m, a.telescope_lever_from_slew_axis_m,
        a.boom_lever_from_luff_pivot_m, a.telescope_lever_from_luff_pivot_m);
    println!(
        "  telescope inclination {:.1} deg; luff cylinders {:.5} m2, lever {:.4} m",
        a.telescope_inclination_deg, a.luff_cylinder_area_m2, a.luff_cylinder_lever_m
    );
    for n in &a.notes {
        println!("  - {n}");
    }
}

fn print_inertia(r: &InertiaReport) {
    let p = &r.pose;
    println!(
        "pose: slew {} deg, luff {} deg, telescope {} m, heel {} deg, trim {} deg",
        p.slew_deg, p.luff_deg, p.telescope_m, p.heel_deg, p.trim_deg
    );
    println!("joint-space mass matrix (slew, luff, telescope; kg m2, kg m, kg):");
    for row in &r.mass_matrix {
        println!("  [{:14.1} {:14.1} {:14.1}]", row[0], row[1], row[2]);
    }
    let g = &r.gravity_load;
    println!(
        "gravity load to hold the pose: slew {:.1} N m, luff {:.1} N m, telescope {:.1} N",
        g[0], g[1], g[2]
    );
    let e = &r.equivalent;
    let d = &r.relative_difference;
    println!("spec hand model (appendix C.4)          value   vs mass matrix");
    println!(
        "  slew inertia        {:14.1} kg m2   {:+.3} %",
        e.slew_inertia_kgm2,
        100.0 * d.slew_inertia
    );
    println!(
        "  luff inertia        {:14.1} kg m2   {:+.3} %",
        e.luff_inertia_kgm2,
        100.0 * d.luff_inertia
    );
    println!(
        "  luff cylinder mass  {:14.1} kg      {:+.3} %",
        e.luff_cylinder_mass_kg,
        100.0 * d.luff_cylinder_mass
    );
    println!(
        "  telescope mass      {:14.1} kg      {:+.3} %",
        e.telescope_mass_kg,
        100.0 * d.telescope_mass
    );
    println!(
        "  winch inertia       {:14.2} kg m2 (at the drum, eq. 2.47)",
        e.telescope_winch_inertia_kgm2
    );
}

fn print_static(r: &StaticReport) {
    let p = &r.settled_pose;
    println!(
        "{} backend, settled {} after {:.1} s{}",
        r.backend,
        r.settled,
        r.settle_time_s,
        r.reason
            .as_ref()
            .map(|x| format!(" ({x})"))
            .unwrap_or_default()
    );
    println!(
        "pose: slew {:.4} deg, luff {:.4} deg, telescope {:.4} m, heel {} deg, trim {} deg",
        p.slew_deg, p.luff_deg, p.telescope_m, p.heel_deg, p.trim_deg
    );
    println!(
        "luff      chamber A {:7.2} bar  chamber B {:7.2} bar  load pressure {:7.2} bar (eq. 2.78)",
        r.luff.chamber_a_bar, r.luff.chamber_b_bar, r.luff.load_pressure_bar
    );
    for (name, m) in [("slew", &r.slew), ("telescope", &r.telescope)] {
        println!(
            "{name:9} port A    {:7.2} bar  port B    {:7.2} bar  delta p       {:7.2} bar",
            m.port_a_bar, m.port_b_bar, m.delta_p_bar
        );
    }
    let j = &r.joint_loads;
    println!(
        "joint loads: slew {:.1} N m, luff {:.1} N m, telescope {:.1} N",
        j.slew_torque_nm, j.luff_torque_nm, j.telescope_force_n
    );
    let s = &r.stop_loads;
    println!(
        "end stops:   slew {:.1} N m, luff {:.1} N m, luff cylinder {:.1} N, telescope {:.1} N",
        s.slew_torque_nm, s.luff_torque_nm, s.luff_cylinder_force_n, s.telescope_force_n
    );
    if let Some(f) = r.contact_force_n {
        println!("turbine contact: {f:.1} N");
    }
}

fn print_crosscheck(r: &CrossCheck) {
    println!(
        "scenario {} ({} s, mechanics step {} s, {} hydraulic substeps): equivalent - multibody",
        r.scenario, r.duration_s, r.mechanics_step_s, r.hydraulic_substeps
    );
    println!(
        "  {:28} {:>12} {:>12} {:>10}",
        "signal", "max |diff|", "rms", "at (s)"
    );
    for d in &r.differences {
        println!(
            "  {:28} {:>9.4} {:<3}{:>9.4} {:<3}{:>9.3}",
            d.signal, d.max_abs, d.unit, d.rms, d.unit, d.time_of_max_s
        );
    }
}
