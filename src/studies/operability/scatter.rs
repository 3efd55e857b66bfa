//! A wave scatter diagram: the probability of each (Hs, Tp) cell, and the percentage of
//! time a gangway with given limiting Hs can work.
//!
//! The file is CSV, `#` starts a comment, the header is `hs_m,tp_s,probability`: one row
//! per cell, `hs_m` the cell's *upper* Hs bound (a cell counts as workable only when all of
//! it is: conservative), `tp_s` its centre, `probability` any non-negative weight (they
//! are normalised to sum to one). The shipped diagrams are
//! `model/operability/scatter-north-atlantic.csv` and `scatter-north-sea.csv`; each header
//! says where it comes from.

use serde::Serialize;

use crate::base::error::{Error, Result};

pub const EMBEDDED_NAME: &str = "north-atlantic (built-in)";
const EMBEDDED: &str = include_str!("../../../model/operability/scatter-north-atlantic.csv");
const EMBEDDED_FILE: &str = "model/operability/scatter-north-atlantic.csv (embedded)";
pub const NORTH_SEA_NAME: &str = "north-sea (built-in)";
const NORTH_SEA: &str = include_str!("../../../model/operability/scatter-north-sea.csv");
const NORTH_SEA_FILE: &str = "model/operability/scatter-north-sea.csv (embedded)";

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cell {
    pub hs_m: f64,
    pub tp_s: f64,
    pub probability: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Scatter {
    pub name: String,
    /// Normalised: the probabilities sum to one.
    pub cells: Vec<Cell>,
}

/// The workable share of the scatter diagram for one heading.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Operability {
    /// Of all the diagram's time, in %.
    pub percent: f64,
    /// The diagram's time whose Tp lies inside the study's Tp range, in % (the rest counts
    /// as not workable).
    pub covered_percent: f64,
    /// Some limit was not reached on the grid (it passed at the top Hs): the true
    /// percentage may be higher.
    pub lower_bound: bool,
}

impl Scatter {
    /// The North Atlantic's (DNV-RP-C205's joint model).
    pub fn embedded() -> Scatter {
        Scatter::parse(EMBEDDED_NAME, EMBEDDED_FILE, EMBEDDED).expect("the shipped diagram parses")
    }

    /// A North Sea wind-farm area's (a year of the coastDat-2 hindcast).
    pub fn north_sea() -> Scatter {
        Scatter::parse(NORTH_SEA_NAME, NORTH_SEA_FILE, NORTH_SEA)
            .expect("the shipped diagram parses")
    }

    /// The shipped diagrams: the North Atlantic's, then the North Sea's.
    pub fn shipped() -> Vec<Scatter> {
        vec![Scatter::embedded(), Scatter::north_sea()]
    }

    pub fn load(path: &std::path::Path) -> Result<Scatter> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
            file: file.clone(),
            source,
        })?;
        Scatter::parse(&file, &file, &text)
    }

    pub fn parse(name: &str, file: &str, text: &str) -> Result<Scatter> {
        let bad = |line: usize, message: String| Error::Syntax {
            file: file.to_string(),
            line,
            message,
        };
        let mut rows = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.split('#').next().unwrap_or("").trim()))
            .filter(|(_, l)| !l.is_empty());
        match rows.next() {
            Some((_, h)) if h.replace(' ', "") == "hs_m,tp_s,probability" => {}
            Some((i, h)) => {
                return Err(bad(
                    i,
                    format!("header = {h:?}: must be hs_m,tp_s,probability"),
                ))
            }
            None => return Err(bad(1, "no rows: the diagram is empty".into())),
        }
        let mut cells = Vec::new();
        for (i, l) in rows {
            let f: Vec<&str> = l.split(',').map(str::trim).collect();
            if f.len() != 3 {
                return Err(bad(i, format!("{l:?}: want 3 fields, found {}", f.len())));
            }
            let mut v = [0.0; 3];
            for (k, (name, text)) in ["hs_m", "tp_s", "probability"].iter().zip(&f).enumerate() {
                v[k] = text
                    .parse()
                    .ok()
                    .filter(|x: &f64| x.is_finite())
                    .ok_or_else(|| bad(i, format!("{name} = {text}: not a finite number")))?;
            }
            if v[0] <= 0.0 || v[1] <= 0.0 || v[2] < 0.0 {
                return Err(bad(
                    i,
                    format!("{l:?}: hs_m and tp_s must be positive, probability non-negative"),
                ));
            }
            cells.push(Cell {
                hs_m: v[0],
                tp_s: v[1],
                probability: v[2],
            });
        }
        let total: f64 = cells.iter().map(|c| c.probability).sum();
        if total.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return Err(bad(1, "probability: the cells sum to zero".into()));
        }
        for c in &mut cells {
            c.probability /= total;
        }
        Ok(Scatter {
            name: name.to_string(),
            cells,
        })
    }

    /// The workable share for limits per study Tp (ascending `tp_s`, `limits[i]` the
    /// limiting Hs at `tp_s[i]`, None: not even the lowest passes; `reached[i]`: a failure
    /// was found). A cell between two study Tp takes the lower of their limits; a cell
    /// outside the study's Tp range counts as not workable.
    pub fn operability(
        &self,
        tp_s: &[f64],
        limits: &[Option<f64>],
        reached: &[bool],
    ) -> Operability {
        let (lo, hi) = (tp_s[0], tp_s[tp_s.len() - 1]);
        let limit_at = |tp: f64| -> (f64, bool) {
            let below = tp_s.iter().rposition(|t| *t <= tp).unwrap_or(0);
            let above = tp_s.iter().position(|t| *t >= tp).unwrap_or(tp_s.len() - 1);
            let l = |i: usize| limits[i].unwrap_or(0.0);
            (l(below).min(l(above)), !(reached[below] && reached[above]))
        };
        let (mut workable, mut covered, mut open) = (0.0, 0.0, false);
        for c in &self.cells {
            if c.tp_s < lo || c.tp_s > hi {
                continue;
            }
            covered += c.probability;
            let (limit, unreached) = limit_at(c.tp_s);
            if c.hs_m <= limit {
                workable += c.probability;
            } else if unreached {
                open = true;
            }
        }
        Operability {
            percent: 100.0 * workable,
            covered_percent: 100.0 * covered,
            lower_bound: open,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_hand_made_diagram_gives_its_hand_counted_share() {
        let text = "# test\nhs_m,tp_s,probability\n1,6,2\n2,6,1\n1,8,1\n3,8,4\n1,20,2\n";
        let s = Scatter::parse("t", "t.csv", text).unwrap();
        // Limits: Tp 6 -> 2 m, Tp 8 -> 1 m (both reached). Workable: (1,6) 2, (2,6) 1,
        // (1,8) 1 of 10; Tp 20 lies outside the study.
        let o = s.operability(&[6.0, 8.0], &[Some(2.0), Some(1.0)], &[true, true]);
        assert!((o.percent - 40.0).abs() < 1e-12, "{o:?}");
        assert!((o.covered_percent - 80.0).abs() < 1e-12);
        assert!(!o.lower_bound);
        // Tp 7 between them takes the lower limit.
        let s = Scatter::parse("t", "t.csv", "hs_m,tp_s,probability\n1.5,7,1\n").unwrap();
        assert_eq!(
            s.operability(&[6.0, 8.0], &[Some(2.0), Some(1.0)], &[true, true])
                .percent,
            0.0
        );
    }

    #[test]
    fn bad_diagrams_are_refused_with_their_line() {
        for (text, needle) in [
            ("hs,tp\n", "header"),
            ("hs_m,tp_s,probability\n1,6\n", ":2:"),
            ("hs_m,tp_s,probability\n1,6,nan\n", "probability = nan"),
            ("hs_m,tp_s,probability\n1,6,0\n", "sum to zero"),
            ("", "empty"),
        ] {
            let e = Scatter::parse("t", "t.csv", text).unwrap_err().to_string();
            assert!(e.contains(needle), "{text:?}: {e}");
        }
    }
}
