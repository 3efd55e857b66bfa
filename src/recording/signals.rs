//! The plotted signals: a fixed table of plot groups, one entity each, whose series share a
//! unit and a plot. Values are buffered per step and sent as columns (`send_columns`), one
//! multi-instance `Scalars` row per step and group, which costs a fraction of one entity
//! per signal.

use std::sync::Arc;

use rerun::external::arrow::array::{ArrayRef, Float64Array};
use rerun::{RecordingStream, TimeColumn};

use crate::base::error::Result;
use crate::control::CommandFrame;
use crate::sim::simulation::Outputs;

use super::{rerun_error, send_in_order, TIMELINE};
pub use crate::scenario::plot_groups::PlotOptions;

pub use crate::runtime::signals::{for_each, groups, Group};

/// One interval's extremes per signal, for min/max decimation.
struct Extremes {
    /// (value, step in interval) of the minimum and the maximum; NaN until a finite value.
    min: Vec<(f64, usize)>,
    max: Vec<(f64, usize)>,
    /// Steps seen in this interval, and the first and last times.
    steps: usize,
    first_s: f64,
    last_s: f64,
}

/// Buffers the rows of the selected signals between sends, every step or decimated.
pub struct PlotColumns {
    /// The rows since the last send.
    pending: PlotBatch,
    /// Per signal of [`for_each`]: recorded or not.
    selected: Vec<bool>,
    all_selected: bool,
    every_steps: usize,
    extremes: Extremes,
    /// The step's selected values (scratch).
    row: Vec<f64>,
}

/// Rows taken from [`PlotColumns`], to be sent (on any thread).
pub struct PlotBatch {
    root: String,
    groups: Arc<[Group]>,
    /// Signals per row.
    width: usize,
    times_s: Vec<f64>,
    /// Row-major: `width` values per step.
    values: Vec<f64>,
}

impl PlotColumns {
    /// Columns for the signals of `s` that `options` selects, under `root`; names each
    /// series in the legend (`<root> <series>` under a root, so overlaid runs are told
    /// apart), in the colours of `palette` if given (one per series of a group, cycled).
    pub fn new(
        rec: &RecordingStream,
        root: &str,
        s: &Outputs,
        control: Option<&CommandFrame>,
        options: &PlotOptions,
        palette: Option<&[[u8; 3]]>,
    ) -> Result<PlotColumns> {
        let all = groups(s, control);
        let selected: Vec<bool> = all
            .iter()
            .flat_map(|g| std::iter::repeat_n(options.selects(&g.path), g.series.len()))
            .collect();
        let groups: Vec<Group> = all
            .into_iter()
            .filter(|g| options.selects(&g.path))
            .collect();
        let label = root.trim_end_matches('/');
        for g in &groups {
            let names = g.series.iter().map(|n| {
                if label.is_empty() {
                    n.clone()
                } else {
                    format!("{label} {n}")
                }
            });
            let mut lines = rerun::SeriesLines::new().with_names(names);
            if let Some(p) = palette {
                lines = lines.with_colors((0..g.series.len()).map(|k| {
                    let [r, g, b] = p[k % p.len()];
                    rerun::Color::from_rgb(r, g, b)
                }));
            }
            rec.log_static(format!("{root}{}", g.path), &lines)
                .map_err(rerun_error)?;
        }
        let width: usize = groups.iter().map(|g| g.series.len()).sum();
        Ok(PlotColumns {
            pending: PlotBatch {
                root: root.to_string(),
                width,
                groups: groups.into(),
                times_s: vec![],
                values: vec![],
            },
            all_selected: selected.iter().all(|&s| s),
            selected,
            every_steps: options.every_steps.max(1),
            extremes: Extremes {
                min: vec![(f64::NAN, 0); width],
                max: vec![(f64::NAN, 0); width],
                steps: 0,
                first_s: 0.0,
                last_s: 0.0,
            },
            row: Vec::with_capacity(width),
        })
    }

    /// The plot groups, in order.
    pub fn groups(&self) -> &[Group] {
        &self.pending.groups
    }

    /// Takes in the step: its row, or its part of the interval's extremes.
    pub fn push(&mut self, s: &Outputs, control: Option<&CommandFrame>) {
        if self.every_steps == 1 && self.all_selected {
            // The default, every signal at every step: straight into the batch.
            let p = &mut self.pending;
            for_each(s, control, |_, v| p.values.push(v));
            p.times_s.push(s.time_s);
            return;
        }
        self.row.clear();
        let (row, selected) = (&mut self.row, &self.selected);
        let mut k = 0;
        for_each(s, control, |_, v| {
            if selected[k] {
                row.push(v);
            }
            k += 1;
        });
        debug_assert_eq!(row.len(), self.pending.width);
        if self.every_steps == 1 {
            self.pending.values.extend_from_slice(&self.row);
            self.pending.times_s.push(s.time_s);
            return;
        }
        let x = &mut self.extremes;
        if x.steps == 0 {
            x.first_s = s.time_s;
        }
        x.last_s = s.time_s;
        for (i, &v) in self.row.iter().enumerate() {
            if v.is_nan() {
                continue;
            }
            if x.min[i].0.is_nan() || v < x.min[i].0 {
                x.min[i] = (v, x.steps);
            }
            if x.max[i].0.is_nan() || v > x.max[i].0 {
                x.max[i] = (v, x.steps);
            }
        }
        x.steps += 1;
        if x.steps == self.every_steps {
            self.close_interval();
        }
    }

    /// Emits the interval's two rows (its first and last step's times): per signal, the
    /// extreme that came first, then the other.
    pub fn close_interval(&mut self) {
        let x = &mut self.extremes;
        if x.steps == 0 {
            return;
        }
        let p = &mut self.pending;
        for (min, max) in x.min.iter().zip(&x.max) {
            p.values.push(if min.1 <= max.1 { min.0 } else { max.0 });
        }
        for (min, max) in x.min.iter().zip(&x.max) {
            p.values.push(if min.1 <= max.1 { max.0 } else { min.0 });
        }
        p.times_s.push(x.first_s);
        p.times_s.push(x.last_s);
        x.min.fill((f64::NAN, 0));
        x.max.fill((f64::NAN, 0));
        x.steps = 0;
    }

    /// The rows buffered so far; the buffer starts again, empty, with room for as many.
    pub fn take(&mut self) -> PlotBatch {
        let p = &self.pending;
        let empty = PlotBatch {
            root: p.root.clone(),
            groups: p.groups.clone(),
            width: p.width,
            times_s: Vec::with_capacity(p.times_s.len()),
            values: Vec::with_capacity(p.values.len()),
        };
        std::mem::replace(&mut self.pending, empty)
    }
}

impl PlotBatch {
    /// Sends the rows, one column chunk per group.
    pub fn send(&self, rec: &RecordingStream) -> Result<()> {
        let steps = self.times_s.len();
        if steps == 0 {
            return Ok(());
        }
        let time = TimeColumn::new_duration_secs(TIMELINE, self.times_s.iter().copied());
        let mut first = 0;
        for g in self.groups.iter() {
            let n = g.series.len();
            let mut values = Vec::with_capacity(n * steps);
            for row in self.values.chunks_exact(self.width) {
                values.extend_from_slice(&row[first..first + n]);
            }
            // The Float64 array straight from the buffer: the same arrow data `Scalars::new`
            // builds, without its per-value conversion.
            let array: ArrayRef = Arc::new(Float64Array::from(values));
            let scalars =
                rerun::SerializedComponentBatch::new(array, rerun::Scalars::descriptor_scalars())
                    .partitioned(std::iter::repeat_n(n, steps))
                    .map_err(rerun_error)?;
            send_in_order(
                rec,
                format!("{}{}", self.root, g.path),
                time.clone(),
                [scalars],
            )?;
            first += n;
        }
        Ok(())
    }
}
