//! The study's grid: `start:stop:step` ranges of Hs, Tp and heading, as the command line
//! writes them (`--hs-m 0.5:4.0:0.5`), or a single value (`--tp-s 8`).

use serde::{Deserialize, Serialize};

/// One axis of the grid, in its own unit (the unit is in the field name that holds it).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GridAxis {
    /// The values, ascending.
    pub values: Vec<f64>,
}

impl GridAxis {
    /// Parses `start:stop:step` (stop included when the steps land on it within 1e-9 of a
    /// step) or one value. Errors say what is wrong with the text, for `--flag = text: why`.
    pub fn parse(text: &str) -> std::result::Result<GridAxis, String> {
        let parts: Vec<&str> = text.split(':').collect();
        let number = |s: &str| -> std::result::Result<f64, String> {
            let v: f64 = s.trim().parse().map_err(|_| {
                format!("{s:?} is not a number (write start:stop:step or one value)")
            })?;
            if v.is_finite() {
                Ok(v)
            } else {
                Err(format!("{s} is not finite"))
            }
        };
        let values = match parts.as_slice() {
            [one] => vec![number(one)?],
            [start, stop, step] => {
                let (start, stop, step) = (number(start)?, number(stop)?, number(step)?);
                if step <= 0.0 {
                    return Err(format!("the step {step} must be positive"));
                }
                if stop < start {
                    return Err(format!(
                        "the grid is inverted: stop {stop} is below start {start}"
                    ));
                }
                let n = ((stop - start) / step + 1e-9).floor() as usize + 1;
                if n > 1000 {
                    return Err(format!("{n} values; at most 1000"));
                }
                // Each value from its index, not by accumulation: 0.1 steps stay exact to
                // one rounding.
                (0..n).map(|i| start + i as f64 * step).collect()
            }
            _ => return Err("write start:stop:step or one value".into()),
        };
        Ok(GridAxis { values })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_include_their_stop_and_refuse_inverted_or_empty_ones() {
        assert_eq!(
            GridAxis::parse("0.5:4.0:0.5").unwrap().values,
            vec![0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0]
        );
        assert_eq!(GridAxis::parse("0:180:30").unwrap().values.len(), 7);
        assert_eq!(GridAxis::parse("8").unwrap().values, vec![8.0]);
        assert_eq!(GridAxis::parse("4:12:5").unwrap().values, vec![4.0, 9.0]);
        for bad in [
            "4:1:1", "1:4:0", "1:4:-1", "a:4:1", "1:4", "", "nan", "1:inf:1",
        ] {
            assert!(GridAxis::parse(bad).is_err(), "{bad:?} accepted");
        }
        assert!(GridAxis::parse("4:1:1").unwrap_err().contains("inverted"));
    }
}
