//! The layout a person sees on opening a recording: the 3D view beside the pressure plots of
//! each circuit, and tabs for the rest.
//!
//! Written into the blueprint store by hand, because rerun 0.36's Rust blueprint API cannot
//! set a time-series view's properties (the Python one can). Each time-series view gets:
//! - its legend in a corner where it hides the least: top right in a file, over the run's
//!   end rather than its start; top left in a live viewer, over the oldest part of the window
//!   rather than the newest data;
//! - in a live viewer, a scrolling window of the last [`LIVE_WINDOW_S`] of simulated time; in a
//!   file, the whole run (the viewer's own default is a window about the cursor).
//!
//! In a cross-check (two roots) each plot's title gives the colour key: the multibody's
//! series are drawn in blues, the equivalent backend's in oranges
//! ([`crate::studies::crosscheck::PALETTES`]).
//!
//! The ids are fixed (not random), so the same run gives the same blueprint.

use rerun::blueprint::components::{
    ColumnShare, ContainerKind, Corner2D, IncludedContent, PanelState, PlayState, QueryExpression,
    RootContainer, RowShare, ViewClass,
};
use rerun::components::Name;
use rerun::external::re_log_types::BlueprintActivationCommand;
use rerun::external::re_sdk_types::blueprint::archetypes::{
    ContainerBlueprint, PanelBlueprint, PlotLegend, TimeAxis, TimePanelBlueprint, ViewBlueprint,
    ViewContents, ViewportBlueprint,
};
use rerun::external::re_sdk_types::datatypes::{TimeInt, TimeRange, TimeRangeBoundary};
use rerun::RecordingStream;

use super::{rerun_error, TIMELINE};
use crate::base::error::Result;

/// The window of a live viewer's time-series views, in s of simulated time.
pub const LIVE_WINDOW_S: f64 = 60.0;

/// A piece of the layout.
enum Node {
    View {
        class: &'static str,
        name: String,
        contents: Vec<String>,
    },
    Container {
        kind: ContainerKind,
        children: Vec<Node>,
        column_shares: Vec<f32>,
        row_shares: Vec<f32>,
    },
}

fn container(kind: ContainerKind, children: Vec<Node>) -> Node {
    Node::Container {
        kind,
        children,
        column_shares: vec![],
        row_shares: vec![],
    }
}

/// The layout for runs under `roots` ("" for one run; two roots overlay in every plot).
fn layout(roots: &[&str]) -> Node {
    let contents = |paths: &[&str]| {
        roots
            .iter()
            .flat_map(|r| paths.iter().map(move |p| format!("/{r}{p}")))
            .collect::<Vec<_>>()
    };
    // Two runs overlaid (a cross-check): the colour key in every plot's title, since a
    // legend in a short plot lists only some of the series.
    let key = if roots.len() == 2 {
        format!(
            " · blue: {}, orange: {}",
            roots[0].trim_end_matches('/'),
            roots[1].trim_end_matches('/')
        )
    } else {
        String::new()
    };
    let plot = |name: &str, paths: &[&str]| Node::View {
        class: "TimeSeries",
        name: format!("{name}{key}"),
        contents: contents(paths),
    };
    let tabs = vec![
        plot("joint angles (deg)", &["joints/angles"]),
        plot("joint rates (deg/s)", &["joints/rates"]),
        plot("telescope (m, m/s)", &["joints/telescope"]),
        plot("luff cylinder force (kN)", &["forces/luff"]),
        plot("slew torque (kN m)", &["forces/slew"]),
        plot("telescope force (kN)", &["forces/telescope"]),
        plot("contact force (kN)", &["forces/contact"]),
        plot("spools and commands", &["valves/**"]),
        plot("control: hover error (mm)", &["control/tip_error"]),
        plot("control: bumper force (kN)", &["control/bumper"]),
        plot("control: mode", &["control/mode"]),
        plot("safety: brakes (1 = holds)", &["brakes"]),
        plot("control: alarm word", &["control/alarms"]),
        plot("control: commands", &["control/commands"]),
        plot(
            "control: command parts",
            &[
                "control/parts_slew",
                "control/parts_luff",
                "control/parts_telescope",
            ],
        ),
        plot("flows (l/min)", &["flows/**"]),
        plot("cavitation: void per node (l)", &["voids/**"]),
        plot("vessel (m)", &["vessel/translation"]),
        plot("vessel (deg)", &["vessel/rotation"]),
        Node::View {
            class: "TextLog",
            name: "alarms".into(),
            contents: contents(&["alarms"]),
        },
    ];
    let right = Node::Container {
        kind: ContainerKind::Vertical,
        children: vec![
            plot("luffing pressures (bar)", &["pressures/luffing"]),
            plot("slew pressures (bar)", &["pressures/slew"]),
            plot("telescope pressures (bar)", &["pressures/telescope"]),
            container(ContainerKind::Tabs, tabs),
        ],
        column_shares: vec![],
        row_shares: vec![1.0, 1.0, 1.0, 1.3],
    };
    Node::Container {
        kind: ContainerKind::Horizontal,
        children: vec![
            Node::View {
                class: "3D",
                name: "gangway".into(),
                contents: contents(&["world/**"]),
            },
            right,
        ],
        column_shares: vec![0.55, 0.45],
        row_shares: vec![],
    }
}

/// Logs the blueprint store's entities.
struct Writer<'a> {
    bp: &'a RecordingStream,
    live: bool,
    next_id: u64,
}

impl Writer<'_> {
    /// A fixed id: `(kind, n)` as a UUID.
    fn id(&mut self, kind: u32) -> ([u8; 16], String) {
        self.next_id += 1;
        let n = self.next_id;
        let text = format!("{kind:08x}-0000-4000-8000-{n:012x}");
        let hex: String = text.chars().filter(|c| *c != '-').collect();
        let mut bytes = [0u8; 16];
        for (k, b) in bytes.iter_mut().enumerate() {
            *b = u8::from_str_radix(&hex[2 * k..2 * k + 2], 16).expect("hex");
        }
        (bytes, text)
    }

    /// Logs `node` (children first) and returns its path and id.
    fn log(&mut self, node: &Node) -> Result<(String, [u8; 16])> {
        match node {
            Node::View {
                class,
                name,
                contents,
            } => {
                let (bytes, id) = self.id(0x7669_6577);
                let path = format!("view/{id}");
                let log =
                    |p: String, a: &dyn rerun::AsComponents| self.bp.log(p, a).map_err(rerun_error);
                log(
                    format!("{path}/ViewContents"),
                    &ViewContents::new(contents.iter().map(|q| QueryExpression(q.clone().into()))),
                )?;
                log(
                    path.clone(),
                    &ViewBlueprint::new(ViewClass((*class).into()))
                        .with_display_name(Name(name.clone().into()))
                        .with_space_origin("/"),
                )?;
                if *class == "TimeSeries" {
                    let corner = if self.live {
                        Corner2D::LeftTop
                    } else {
                        Corner2D::RightTop
                    };
                    log(
                        format!("{path}/PlotLegend"),
                        &PlotLegend::new().with_corner(corner),
                    )?;
                    // Live: the last minute, scrolling; a file: the whole run.
                    let window = if self.live {
                        TimeRange {
                            start: TimeRangeBoundary::CursorRelative(TimeInt(
                                -(LIVE_WINDOW_S * 1e9) as i64,
                            )),
                            end: TimeRangeBoundary::CursorRelative(TimeInt(0)),
                        }
                    } else {
                        TimeRange {
                            start: TimeRangeBoundary::Infinite,
                            end: TimeRangeBoundary::Infinite,
                        }
                    };
                    log(
                        format!("{path}/TimeAxis"),
                        &TimeAxis::new().with_view_range(window),
                    )?;
                }
                Ok((path, bytes))
            }
            Node::Container {
                kind,
                children,
                column_shares,
                row_shares,
            } => {
                let mut paths = Vec::new();
                for c in children {
                    paths.push(self.log(c)?.0);
                }
                let (bytes, id) = self.id(0x636f_6e74);
                let path = format!("container/{id}");
                let mut arch = ContainerBlueprint::new(*kind)
                    .with_contents(paths.into_iter().map(|p| IncludedContent(p.into())));
                if !column_shares.is_empty() {
                    arch =
                        arch.with_col_shares(column_shares.iter().map(|&s| ColumnShare(s.into())));
                }
                if !row_shares.is_empty() {
                    arch = arch.with_row_shares(row_shares.iter().map(|&s| RowShare(s.into())));
                }
                self.bp.log(path.clone(), &arch).map_err(rerun_error)?;
                Ok((path, bytes))
            }
        }
    }
}

/// Sends the blueprint for runs under `roots` into `rec`, made active and default.
pub fn send(rec: &RecordingStream, app: &'static str, roots: &[&str], live: bool) -> Result<()> {
    let (bp, storage) = rerun::RecordingStreamBuilder::new(app)
        .blueprint()
        .memory()
        .map_err(rerun_error)?;
    // The viewer reads blueprint data on this timeline.
    bp.set_time_sequence("blueprint", 0);
    let mut w = Writer {
        bp: &bp,
        live,
        next_id: 0,
    };
    let (_, root) = w.log(&layout(roots))?;
    bp.log(
        "viewport",
        &ViewportBlueprint::new()
            .with_root_container(RootContainer(rerun::datatypes::Uuid { bytes: root }))
            .with_auto_layout(false)
            .with_auto_views(false),
    )
    .map_err(rerun_error)?;
    // The views get the room; the cursor follows the newest data, so a finished file opens on
    // its last state with every plot whole, and a live run scrolls.
    for panel in ["blueprint_panel", "selection_panel"] {
        bp.log(
            panel,
            &PanelBlueprint::new().with_state(PanelState::Collapsed),
        )
        .map_err(rerun_error)?;
    }
    bp.log(
        "time_panel",
        &TimePanelBlueprint::new()
            .with_state(PanelState::Collapsed)
            .with_timeline(TIMELINE)
            .with_play_state(PlayState::Following),
    )
    .map_err(rerun_error)?;
    bp.flush_blocking().map_err(rerun_error)?;
    let msgs = storage.take();
    let blueprint_id = msgs
        .first()
        .map(|m| m.store_id().clone())
        .ok_or_else(|| rerun_error("the blueprint is empty"))?;
    rec.send_blueprint(
        msgs,
        BlueprintActivationCommand {
            blueprint_id,
            make_active: true,
            make_default: true,
        },
    );
    Ok(())
}
