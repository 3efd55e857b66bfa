//! `operability.png`: one heat map per table, Tp as rows and heading as columns, each cell
//! coloured by its limiting Hs and labelled with it (plotters' bitmap backend into a
//! buffer, encoded by png; the font is DejaVu Sans, compiled in). It draws a plain
//! [`HeatMap`]: the report decides what the numbers are.

use std::path::Path;
use std::sync::Once;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::base::error::{Error, Result};

/// What the picture holds: labels and colours, nothing of the study.
#[derive(Debug, Clone)]
pub struct HeatMap {
    /// The rows' labels (Tp, ascending downwards) and the columns' (headings).
    pub rows: Vec<String>,
    pub columns: Vec<String>,
    /// One panel per table, side by side.
    pub panels: Vec<Panel>,
    /// The line under the panels.
    pub footer: String,
}

/// One table's panel.
#[derive(Debug, Clone)]
pub struct Panel {
    pub title: String,
    /// Per row and column: the colour's place from red (0) to green (1), and the label.
    pub cells: Vec<Vec<(f64, String)>>,
    /// Under each column.
    pub column_notes: Vec<String>,
}

const FONT: &[u8] = include_bytes!("../../../model/fonts/DejaVuSans.ttf");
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

/// Draws `map`'s panels side by side into a PNG at `path`.
pub fn draw(map: &HeatMap, path: &Path) -> Result<()> {
    register_font();
    let (nt, nh) = (map.rows.len() as u32, map.columns.len() as u32);
    // Wide enough for the axis caption under a narrow grid.
    let panel_w = (LEFT + nh * CELL_W).max(380);
    let panels = map.panels.len().max(1) as u32;
    let width = panels * panel_w + (panels + 1) * GAP;
    let height = TOP + nt * CELL_H + BOTTOM + 24;
    let mut buffer = vec![255u8; (width * height * 3) as usize];
    let failed = |e: &dyn std::fmt::Display| Error::Write {
        file: path.display().to_string(),
        source: std::io::Error::other(e.to_string()),
    };
    {
        let root = BitMapBackend::with_buffer(&mut buffer, (width, height)).into_drawing_area();
        let text = |size: f64, pos: Pos| {
            TextStyle::from(("sans-serif", size).into_font())
                .color(&BLACK)
                .pos(pos)
        };
        let centre = Pos::new(HPos::Center, VPos::Center);
        for (p, t) in map.panels.iter().enumerate() {
            let x0 = GAP + p as u32 * (panel_w + GAP);
            let px = |j: u32| (x0 + LEFT + j * CELL_W) as i32;
            let py = |i: u32| (TOP + i * CELL_H) as i32;
            root.draw(&Text::new(
                t.title.clone(),
                (px(0) + (nh * CELL_W) as i32 / 2, 22),
                text(18.0, centre),
            ))
            .map_err(|e| failed(&e))?;
            for i in 0..nt {
                for j in 0..nh {
                    let (fraction, label) = &t.cells[i as usize][j as usize];
                    let r = [(px(j), py(i)), (px(j + 1) - 1, py(i + 1) - 1)];
                    root.draw(&Rectangle::new(r, colour(*fraction).filled()))
                        .map_err(|e| failed(&e))?;
                    root.draw(&Text::new(
                        label.clone(),
                        (px(j) + CELL_W as i32 / 2, py(i) + CELL_H as i32 / 2),
                        text(13.0, centre),
                    ))
                    .map_err(|e| failed(&e))?;
                }
                root.draw(&Text::new(
                    map.rows[i as usize].clone(),
                    (px(0) - 8, py(i) + CELL_H as i32 / 2),
                    text(13.0, Pos::new(HPos::Right, VPos::Center)),
                ))
                .map_err(|e| failed(&e))?;
            }
            for j in 0..nh {
                root.draw(&Text::new(
                    map.columns[j as usize].clone(),
                    (px(j) + CELL_W as i32 / 2, py(nt) + 12),
                    text(13.0, centre),
                ))
                .map_err(|e| failed(&e))?;
                root.draw(&Text::new(
                    t.column_notes[j as usize].clone(),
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
            map.footer.clone(),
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
