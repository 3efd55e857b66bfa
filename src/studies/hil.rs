//! `gangway hil`'s run: a scenario with a PLC over ADS in the controller's place, paced to
//! the wall clock; its summary is the run's with the link's measurements beside it.

use std::sync::atomic::AtomicBool;

use serde::Serialize;

use crate::base::error::Result;
use crate::hil::{exchange, HilReport, HilSummary, LinkConfig, RemotePlc};
use crate::model::Model;
use crate::runtime::runner::{Link, Sink};
use crate::scenario::Scenario;
use crate::sim::motion_feed::MotionFeed;
use crate::sim::vessel_motion::MotionSource;
use crate::studies::run::{RunOptions, Summary};

/// A HIL run's summary: the run's, and its link's under `hil`.
#[derive(Debug, Clone, Serialize)]
pub struct HilRunSummary {
    #[serde(flatten)]
    pub run: Summary,
    pub hil: HilSummary,
}

/// How to run against a PLC.
pub struct HilOptions<'a> {
    pub link: LinkConfig,
    /// The connection made by [`crate::hil::connect`].
    pub exchange: exchange::Exchange,
    /// More sinks: a recorder, a progress bar.
    pub sinks: Vec<&'a mut dyn Sink>,
    /// Set to stop early (Ctrl-C).
    pub stop: &'a AtomicBool,
}

/// Runs `scenario` with the PLC of `opts.exchange` in the controller's place, paced to the
/// wall clock.
pub fn run(model: &Model, scenario: &Scenario, opts: HilOptions) -> Result<HilRunSummary> {
    let link = opts.link;
    // A layout with vessel slots: the PLC owns the waves, and the scenario's sea is not run.
    let feed = link.layout.vessel_motion.map(MotionFeed::new);
    let moved = feed.as_ref().map(|feed| {
        let slots = link.layout.vessel_slots().unwrap_or_default();
        scenario.moved_by(
            MotionSource::Fed(feed.clone()),
            format!("from the PLC ({slots})"),
        )
    });
    let scenario = moved.as_ref().unwrap_or(scenario);
    let (plc, report) = RemotePlc::new(
        opts.exchange,
        link.layout.clone(),
        link.cycle,
        link.timeout,
        format!("ads {}", link.address.net_id_text()),
        feed,
    );
    let result = crate::studies::run::run(
        model,
        scenario,
        RunOptions {
            realtime: false,
            sinks: opts.sinks,
            stop: opts.stop,
            controller: Some((Box::new(plc), Link::direct())),
        },
    );
    let report: Option<HilReport> = report.lock().ok().and_then(|mut r| r.take());
    Ok(HilRunSummary {
        run: result?,
        hil: HilSummary::new(&link, report),
    })
}
