//! The layout a person sees on opening a recording: the 3D view beside the pressure plots of
//! each circuit, and tabs for the rest.

use rerun::blueprint::components::{PanelState, PlayState};
use rerun::blueprint::{
    Blueprint, BlueprintPanel, Horizontal, SelectionPanel, Spatial3DView, Tabs, TimePanel,
    TimeSeriesView, Vertical,
};

use super::TIMELINE;

/// The blueprint for runs under `roots` ("" for one run; two roots overlay in every plot).
pub fn blueprint(roots: &[&str]) -> Blueprint {
    let contents = |paths: &[&str]| {
        roots
            .iter()
            .flat_map(|r| paths.iter().map(move |p| format!("/{r}{p}")))
            .collect::<Vec<_>>()
    };
    let plot =
        |name: &str, paths: &[&str]| TimeSeriesView::new(name).with_contents(contents(paths));
    let view3d = Spatial3DView::new("gangway").with_contents(contents(&["world/**"]));
    Blueprint::new(
        Horizontal::new([
            view3d.into(),
            Vertical::new([
                plot("luffing pressures (bar)", &["pressures/luffing"]).into(),
                plot("slew pressures (bar)", &["pressures/slew"]).into(),
                plot("telescope pressures (bar)", &["pressures/telescope"]).into(),
                Tabs::new([
                    plot("joint angles (deg)", &["joints/angles"]).into(),
                    plot("joint rates (deg/s)", &["joints/rates"]).into(),
                    plot("telescope (m, m/s)", &["joints/telescope"]).into(),
                    plot("luff cylinder force (kN)", &["forces/luff"]).into(),
                    plot("slew torque (kN m)", &["forces/slew"]).into(),
                    plot("telescope force (kN)", &["forces/telescope"]).into(),
                    plot("contact force (kN)", &["forces/contact"]).into(),
                    plot("spools and commands", &["valves/**"]).into(),
                    plot("control: hover error (mm)", &["control/tip_error"]).into(),
                    plot("control: bumper force (kN)", &["control/bumper"]).into(),
                    plot("control: mode", &["control/mode"]).into(),
                    plot("control: commands", &["control/commands"]).into(),
                    plot(
                        "control: command parts",
                        &[
                            "control/parts_slew",
                            "control/parts_luff",
                            "control/parts_telescope",
                        ],
                    )
                    .into(),
                    plot("flows (l/min)", &["flows/**"]).into(),
                    plot("vessel (m)", &["vessel/translation"]).into(),
                    plot("vessel (deg)", &["vessel/rotation"]).into(),
                ])
                .into(),
            ])
            .with_row_shares([1.0, 1.0, 1.0, 1.3])
            .into(),
        ])
        .with_column_shares([0.55, 0.45]),
    )
    // The views get the room; the cursor follows the newest data, so a finished file opens
    // on its last state with every plot whole, and a live run scrolls.
    .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
    .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
    .with_time_panel(
        TimePanel::new()
            .with_state(PanelState::Collapsed)
            .with_timeline(TIMELINE)
            .with_play_state(PlayState::Following),
    )
}
