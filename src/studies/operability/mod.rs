//! The operability study (`gangway operability`): for which sea states (Hs, Tp, heading)
//! the gangway, under its own control system and hydraulics, keeps within its criteria.
//!
//! - [`grid`]: the `start:stop:step` grid of the command line;
//! - [`criteria`]: pass or fail of a case (`model/operability/criteria.toml`);
//! - [`case`]: one case on the twin, from a template scenario;
//! - [`study`](Study): the lines of cases and their search on Hs, run over rayon, whole
//!   or as one shard of N;
//! - [`report`]: the tables (CSV, JSON, Markdown), merged from shards or not;
//! - [`scatter`]: percent operability over a wave scatter diagram;
//! - [`heatmap`]: the picture.
//!
//! A *line* is one (mode, Tp, heading, seed): the cases along Hs for it. Failing is taken
//! as monotonic in Hs for a fixed seed (the record's amplitudes scale with Hs, its phases
//! and frequencies do not, bar DNV's γ(Tp/√Hs)), so a line's limiting Hs is found by
//! its highest sea state and, where that fails, bisection over the grid's Hs values below
//! it: at most 1 + ⌈log2 n⌉ cases for n values, not n, and one where the highest passes.

pub mod case;
pub mod criteria;
pub mod grid;
pub mod heatmap;
pub mod report;
pub mod scatter;
pub mod study;

pub use case::{Case, CaseMode, CaseResult};
pub use criteria::Criteria;
pub use grid::GridAxis;
pub use report::Report;
pub use scatter::Scatter;
pub use study::{Line, LineResult, Shard, ShardFile, Study};
