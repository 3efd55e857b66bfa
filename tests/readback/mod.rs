//! Recordings read back through rerun's own decoder (ChunkStore), for the tests.

#![allow(dead_code)]

use std::collections::BTreeSet;
use std::path::Path;

use gangway::recording::{self, Recorder};
use gangway::scenario::Scenario;
use gangway::studies::run::{run, RunOptions, Summary};
use gangway::Model;

/// Runs `scenario` with a recorder writing to `out` (the scenario's 3D rate and plots, and
/// the control system's signals for a PLC scenario, as `gangway run` records): the
/// recorder, finished, and the run's summary.
pub fn record(model: &Model, scenario: &Scenario, out: &Path) -> (Recorder, Summary) {
    let rec = recording::to_file("gangway-test", out, &[""]).unwrap();
    let mut r = Recorder::new(
        rec,
        model,
        "",
        scenario.transforms_hz(),
        recording::FILE_SEND_PERIOD_S,
    )
    .unwrap()
    .with_plots(scenario.plots().clone());
    if scenario.control() == gangway::scenario::Control::Plc {
        r = r.with_control();
    }
    let stop = std::sync::atomic::AtomicBool::new(false);
    let options = RunOptions {
        realtime: false,
        sinks: vec![&mut r],
        stop: &stop,
        controller: None,
    };
    let summary = run(model, scenario, options).unwrap();
    (r, summary)
}

/// A recording as rerun decodes it.
pub struct Readback {
    store: rerun::ChunkStore,
}

impl Readback {
    pub fn open(path: &Path) -> Readback {
        Readback::open_kind(path, rerun::StoreKind::Recording)
    }

    /// The recording's blueprint.
    pub fn open_blueprint(path: &Path) -> Readback {
        Readback::open_kind(path, rerun::StoreKind::Blueprint)
    }

    fn open_kind(path: &Path, kind: rerun::StoreKind) -> Readback {
        let mut file = std::fs::File::open(path).unwrap();
        let stores =
            rerun::ChunkStore::from_rrd_reader(&rerun::ChunkStoreConfig::DEFAULT, &mut file)
                .unwrap();
        let store = stores
            .into_values()
            .find(|s| s.id().kind() == kind)
            .expect("a store of that kind");
        Readback { store }
    }

    pub fn entities(&self) -> BTreeSet<String> {
        self.store
            .all_entities_sorted()
            .iter()
            .map(|e| e.to_string())
            .collect()
    }

    /// Every (sim time in s, instances of the row) of the component named `component` (a
    /// substring of its identifier) logged at `entity` on the timeline, sorted by time.
    pub fn rows<C: rerun::Component + Clone>(
        &self,
        entity: &str,
        component: &str,
    ) -> Vec<(f64, Vec<C>)> {
        let mut out = vec![];
        for chunk in self.store.physical_chunks() {
            if chunk.entity_path().to_string() != entity || chunk.is_static() {
                continue;
            }
            let Some(times) = chunk.timelines().get(&recording::TIMELINE.into()) else {
                continue;
            };
            let Some(id) = chunk
                .component_descriptors()
                .find(|d| d.component.as_str().contains(component))
                .map(|d| d.component)
            else {
                continue;
            };
            // A duration timeline counts nanoseconds.
            for (t, v) in times.times_raw().iter().zip(chunk.iter_component::<C>(id)) {
                out.push((*t as f64 * 1e-9, v.to_vec()));
            }
        }
        out.sort_by(|a, b| a.0.total_cmp(&b.0));
        out
    }

    /// Every value of the component `component` (its identifier's end) at the entities whose
    /// path ends in `entity_suffix`, on any timeline or static.
    pub fn values_of<C: rerun::Component + Clone>(
        &self,
        entity_suffix: &str,
        component: &str,
    ) -> Vec<C> {
        let mut out = vec![];
        for chunk in self.store.physical_chunks() {
            if !chunk.entity_path().to_string().ends_with(entity_suffix) {
                continue;
            }
            let Some(id) = chunk
                .component_descriptors()
                .find(|d| d.component.as_str().ends_with(component))
                .map(|d| d.component)
            else {
                continue;
            };
            for v in chunk.iter_component::<C>(id) {
                out.extend(v.iter().cloned());
            }
        }
        out
    }

    /// Every text logged at `entity` (a text log's or a document's), static or not.
    pub fn texts(&self, entity: &str) -> Vec<String> {
        self.texts_where(|e| e == entity, ":text")
    }

    /// Every text of the component `component` (its identifier's end), at any entity.
    pub fn texts_of(&self, component: &str) -> Vec<String> {
        self.texts_where(|_| true, component)
    }

    fn texts_where(&self, entity: impl Fn(&str) -> bool, component: &str) -> Vec<String> {
        let mut out = vec![];
        for chunk in self.store.physical_chunks() {
            if !entity(&chunk.entity_path().to_string()) {
                continue;
            }
            let Some(id) = chunk
                .component_descriptors()
                .find(|d| d.component.as_str().ends_with(component))
                .map(|d| d.component)
            else {
                continue;
            };
            for v in chunk.iter_component::<rerun::components::Text>(id) {
                out.extend(v.iter().map(|t| t.0.to_string()));
            }
        }
        out
    }

    /// The series of instance `k` of the scalars at `entity`.
    pub fn series(&self, entity: &str, k: usize) -> Vec<(f64, f64)> {
        self.rows::<rerun::components::Scalar>(entity, "scalars")
            .into_iter()
            .map(|(t, v)| (t, v[k].0 .0))
            .collect()
    }
}
