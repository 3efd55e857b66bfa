//! `operability.png`: one heat map per table, Tp as rows and heading as columns, each cell
//! coloured by its limiting Hs and labelled with it (plotters' bitmap backend into a
//! buffer, encoded by png; the font is DejaVu Sans, compiled in).

use std::path::Path;
use std::sync::Once;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::report::{cell, Report};
use crate::error::{Error, Result};

const FONT: &[u8] = include_bytes!("../../model/fonts/DejaVuSans.ttf");
const CELL_W: u32 = 64;
const CELL_H: u32 = 34;
const LEFT: u32 = 70;
const TOP: u32 = 60;
const BOTTOM: u32 = 70;
const GAP: u32 = 40;

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// Red at the grid's lowest Hs (or below it) to green at its highest.
fn colour(fraction: f64) -> RGBColor {
    let f = fraction.clamp(0.0, 1.0);
    let (r, g) = if f < 0.5 {
        (220.0, 60.0 + 2.0 * f * 160.0)
    } else {
        (220.0 - 2.0 * (f - 0.5) * 170.0, 220.0)
    };
    RGBColor(r as u8, g as u8, 70)
}

/// Draws the report's tables side by side into a PNG at `path`.
pub fn draw(report: &Report, path: &Path) -> Result<()> {
    register_font();
    let study = &report.study;
    let (nt, nh) = (study.tp_s.len() as u32, study.heading_deg.len() as u32);
    // Wide enough for the axis caption under a narrow grid.
    let panel_w = (LEFT + nh * CELL_W).max(380);
    let panels = report.tables.len().max(1) as u32;
    let width = panels * panel_w + (panels + 1) * GAP;
    let height = TOP + nt * CELL_H + BOTTOM + 24;
    let mut buffer = vec![255u8; (width * height * 3) as usize];
    let failed = |e: &dyn std::fmt::Display| Error::Write {
        file: path.display().to_string(),
        source: std::io::Error::other(e.to_string()),
    };
    {
        let root = BitMapBackend::with_buffer(&mut buffer, (width, height)).into_drawing_area();
        let (lo, hi) = (study.hs_m[0], study.hs_m[study.hs_m.len() - 1]);
        let text = |size: f64, pos: Pos| {
            TextStyle::from(("sans-serif", size).into_font())
                .color(&BLACK)
                .pos(pos)
        };
        let centre = Pos::new(HPos::Center, VPos::Center);
        for (p, t) in report.tables.iter().enumerate() {
            let x0 = GAP + p as u32 * (panel_w + GAP);
            let px = |j: u32| (x0 + LEFT + j * CELL_W) as i32;
            let py = |i: u32| (TOP + i * CELL_H) as i32;
            root.draw(&Text::new(
                format!("limiting Hs (m): {}", t.mode),
                (px(0) + (nh * CELL_W) as i32 / 2, 22),
                text(18.0, centre),
            ))
            .map_err(|e| failed(&e))?;
            for i in 0..nt {
                // Tp ascending downwards, as the Markdown table reads.
                for j in 0..nh {
                    let limit = t.limit_hs_m[i as usize][j as usize];
                    let fraction = match limit {
                        None => 0.0,
                        Some(h) if hi > lo => 0.1 + 0.9 * (h - lo) / (hi - lo),
                        Some(_) => 1.0,
                    };
                    let r = [(px(j), py(i)), (px(j + 1) - 1, py(i + 1) - 1)];
                    root.draw(&Rectangle::new(r, colour(fraction).filled()))
                        .map_err(|e| failed(&e))?;
                    let label = cell(study, limit, t.reached[i as usize][j as usize]);
                    root.draw(&Text::new(
                        label,
                        (px(j) + CELL_W as i32 / 2, py(i) + CELL_H as i32 / 2),
                        text(13.0, centre),
                    ))
                    .map_err(|e| failed(&e))?;
                }
                root.draw(&Text::new(
                    format!("{}", study.tp_s[i as usize]),
                    (px(0) - 8, py(i) + CELL_H as i32 / 2),
                    text(13.0, Pos::new(HPos::Right, VPos::Center)),
                ))
                .map_err(|e| failed(&e))?;
            }
            for j in 0..nh {
                let o = &t.operability[j as usize];
                root.draw(&Text::new(
                    format!("{}", study.heading_deg[j as usize]),
                    (px(j) + CELL_W as i32 / 2, py(nt) + 12),
                    text(13.0, centre),
                ))
                .map_err(|e| failed(&e))?;
                root.draw(&Text::new(
                    format!(
                        "{}{:.0} %",
                        if o.lower_bound { ">=" } else { "" },
                        o.percent
                    ),
                    (px(j) + CELL_W as i32 / 2, py(nt) + 32),
                    text(12.0, centre),
                ))
                .map_err(|e| failed(&e))?;
            }
            root.draw(&Text::new(
                "Tp (s)",
                (x0 as i32 + 4, TOP as i32 - 12),
                text(13.0, Pos::new(HPos::Left, VPos::Center)),
            ))
            .map_err(|e| failed(&e))?;
            root.draw(&Text::new(
                "heading (deg); % operable",
                (px(0) + (nh * CELL_W) as i32 / 2, py(nt) + 54),
                text(13.0, centre),
            ))
            .map_err(|e| failed(&e))?;
        }
        root.draw(&Text::new(
            format!(
                "{} s per case, {} seed(s), {} dynamics; operability over the scatter diagram {}",
                study.duration_s,
                study.seeds.len(),
                study.dynamics.name(),
                report.scatter
            ),
            (GAP as i32, (height - 16) as i32),
            text(12.0, Pos::new(HPos::Left, VPos::Center)),
        ))
        .map_err(|e| failed(&e))?;
        root.present().map_err(|e| failed(&e))?;
    }
    let file = std::fs::File::create(path).map_err(|source| Error::Write {
        file: path.display().to_string(),
        source,
    })?;
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(|e| failed(&e))?;
    writer.write_image_data(&buffer).map_err(|e| failed(&e))?;
    writer.finish().map_err(|e| failed(&e))
}
