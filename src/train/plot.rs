//! Learning curves: train.log's validation lines ("step N loss L lr X name value ... (T s)") drawn
//! as one panel per metric (loss, then each validation metric against the step) into a PNG beside
//! the log. Drawn by hand on an RGB buffer with a 3x5 pixel font, so no font file or plotting
//! library is needed.
use crate::error::Result;
use crate::io::pfm::FloatImage;
use std::path::Path;

/// The series of a log: (metric name, [(step, value)]), in the order the log first names them.
pub fn series(log: &str) -> Vec<(String, Vec<(f64, f64)>)> {
    let mut out: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    for line in log.lines() {
        let mut w = line.split_whitespace();
        if w.next() != Some("step") {
            continue;
        }
        let Some(step) = w.next().and_then(|s| s.parse::<f64>().ok()) else { continue };
        let words: Vec<&str> = w.take_while(|t| !t.starts_with('(')).collect();
        for pair in words.chunks(2) {
            let [name, value] = pair else { continue };
            let Ok(v) = value.parse::<f64>() else { continue };
            if *name == "lr" || !v.is_finite() {
                continue;
            }
            match out.iter_mut().find(|(n, _)| n == name) {
                Some((_, s)) => s.push((step, v)),
                None => out.push((name.to_string(), vec![(step, v)])),
            }
        }
    }
    out
}

/// 3x5 glyphs, rows top to bottom, '#' set.
fn glyph(c: char) -> [&'static str; 5] {
    match c {
        '0' => ["###", "#.#", "#.#", "#.#", "###"],
        '1' => [".#.", "##.", ".#.", ".#.", "###"],
        '2' => ["###", "..#", "###", "#..", "###"],
        '3' => ["###", "..#", "###", "..#", "###"],
        '4' => ["#.#", "#.#", "###", "..#", "..#"],
        '5' => ["###", "#..", "###", "..#", "###"],
        '6' => ["###", "#..", "###", "#.#", "###"],
        '7' => ["###", "..#", "..#", ".#.", ".#."],
        '8' => ["###", "#.#", "###", "#.#", "###"],
        '9' => ["###", "#.#", "###", "..#", "###"],
        '.' => ["...", "...", "...", "...", ".#."],
        '-' => ["...", "...", "###", "...", "..."],
        '_' => ["...", "...", "...", "...", "###"],
        'a' => [".#.", "#.#", "###", "#.#", "#.#"],
        'b' => ["##.", "#.#", "##.", "#.#", "##."],
        'c' => ["###", "#..", "#..", "#..", "###"],
        'd' => ["##.", "#.#", "#.#", "#.#", "##."],
        'e' => ["###", "#..", "##.", "#..", "###"],
        'f' => ["###", "#..", "##.", "#..", "#.."],
        'g' => ["###", "#..", "#.#", "#.#", "###"],
        'h' => ["#.#", "#.#", "###", "#.#", "#.#"],
        'i' => ["###", ".#.", ".#.", ".#.", "###"],
        'j' => ["..#", "..#", "..#", "#.#", "###"],
        'k' => ["#.#", "#.#", "##.", "#.#", "#.#"],
        'l' => ["#..", "#..", "#..", "#..", "###"],
        'm' => ["#.#", "###", "###", "#.#", "#.#"],
        'n' => ["##.", "#.#", "#.#", "#.#", "#.#"],
        'o' => ["###", "#.#", "#.#", "#.#", "###"],
        'p' => ["###", "#.#", "###", "#..", "#.."],
        'q' => ["###", "#.#", "#.#", "###", "..#"],
        'r' => ["##.", "#.#", "##.", "#.#", "#.#"],
        's' => ["###", "#..", "###", "..#", "###"],
        't' => ["###", ".#.", ".#.", ".#.", ".#."],
        'u' => ["#.#", "#.#", "#.#", "#.#", "###"],
        'v' => ["#.#", "#.#", "#.#", "#.#", ".#."],
        'w' => ["#.#", "#.#", "###", "###", "#.#"],
        'x' => ["#.#", "#.#", ".#.", "#.#", "#.#"],
        'y' => ["#.#", "#.#", ".#.", ".#.", ".#."],
        'z' => ["###", "..#", ".#.", "#..", "###"],
        _ => ["...", "...", "...", "...", "..."],
    }
}

/// An RGB canvas, row-major (H, W, 3) floats in [0, 1].
struct Canvas {
    w: usize,
    h: usize,
    px: Vec<[f32; 3]>,
}

impl Canvas {
    fn set(&mut self, x: i64, y: i64, c: [f32; 3]) {
        if (0..self.w as i64).contains(&x) && (0..self.h as i64).contains(&y) {
            self.px[y as usize * self.w + x as usize] = c;
        }
    }

    /// `text` at (x, y), each font pixel `scale` x `scale`.
    fn text(&mut self, x: i64, y: i64, text: &str, scale: i64, c: [f32; 3]) {
        for (k, ch) in text.chars().enumerate() {
            for (r, row) in glyph(ch.to_ascii_lowercase()).iter().enumerate() {
                for (q, b) in row.bytes().enumerate() {
                    if b == b'#' {
                        for dy in 0..scale {
                            for dx in 0..scale {
                                self.set(x + (k as i64 * 4 + q as i64) * scale + dx, y + r as i64 * scale + dy, c);
                            }
                        }
                    }
                }
            }
        }
    }

    /// A line from (x0, y0) to (x1, y1), 2 px wide.
    fn line(&mut self, (x0, y0): (f64, f64), (x1, y1): (f64, f64), c: [f32; 3]) {
        let n = ((x1 - x0).abs().max((y1 - y0).abs()).ceil() as usize).max(1);
        for i in 0..=n {
            let t = i as f64 / n as f64;
            let (x, y) = ((x0 + t * (x1 - x0)).round() as i64, (y0 + t * (y1 - y0)).round() as i64);
            for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                self.set(x + dx, y + dy, c);
            }
        }
    }
}

/// A short label of a value: 4 significant digits.
fn label(v: f64) -> String {
    if v.abs() >= 1000.0 {
        format!("{v:.0}")
    } else {
        format!("{:.*}", (3 - v.abs().max(1e-9).log10().floor().clamp(-3.0, 3.0) as i64).max(0) as usize, v)
    }
}

/// Draws one panel per series (its name, min and max on the y axis, the steps on the x axis).
pub fn draw(series: &[(String, Vec<(f64, f64)>)]) -> FloatImage {
    const W: usize = 720;
    const PANEL: usize = 180;
    let (left, right, top, bottom) = (70.0, 20.0, 26.0, 24.0);
    let h = PANEL * series.len().max(1);
    let mut cv = Canvas { w: W, h, px: vec![[1.0; 3]; W * h] };
    let (ink, grid, blue) = ([0.1, 0.1, 0.1], [0.8, 0.8, 0.8], [0.1, 0.35, 0.8]);
    let steps: Vec<f64> = series.iter().flat_map(|(_, s)| s.iter().map(|p| p.0)).collect();
    let (s0, s1) = (steps.iter().copied().fold(f64::INFINITY, f64::min), steps.iter().copied().fold(f64::NEG_INFINITY, f64::max));
    let s1 = if s1 > s0 { s1 } else { s0 + 1.0 };
    for (k, (name, pts)) in series.iter().enumerate() {
        let y0 = (k * PANEL) as f64;
        let (v0, v1) = pts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p.1), b.max(p.1)));
        let (v0, v1) = if v1 > v0 { (v0, v1) } else { (v0 - 0.5, v0 + 0.5) };
        let (px0, px1, py0, py1) = (left, W as f64 - right, y0 + top, y0 + PANEL as f64 - bottom);
        let to = |(s, v): (f64, f64)| (px0 + (s - s0) / (s1 - s0) * (px1 - px0), py1 - (v - v0) / (v1 - v0) * (py1 - py0));
        for g in 0..=4 {
            let y = py0 + g as f64 * (py1 - py0) / 4.0;
            cv.line((px0, y), (px1, y), grid);
        }
        cv.line((px0, py0), (px0, py1), ink);
        cv.line((px0, py1), (px1, py1), ink);
        cv.text(px0 as i64, (y0 + 6.0) as i64, name, 3, ink);
        cv.text(4, py0 as i64, &label(v1), 2, ink);
        cv.text(4, (py1 - 10.0) as i64, &label(v0), 2, ink);
        cv.text(px0 as i64, (py1 + 8.0) as i64, &format!("{s0:.0}"), 2, ink);
        let last = format!("{s1:.0}");
        cv.text((px1 - 8.0 * last.len() as f64) as i64, (py1 + 8.0) as i64, &last, 2, ink);
        for p in pts.windows(2) {
            cv.line(to(p[0]), to(p[1]), blue);
        }
        if let [p] = pts.as_slice() {
            cv.line(to(*p), to(*p), blue);
        }
    }
    let mut data = vec![0.0; 3 * W * h];
    for (i, p) in cv.px.iter().enumerate() {
        for c in 0..3 {
            data[c * W * h + i] = p[c];
        }
    }
    FloatImage { channels: 3, height: h, width: W, data }
}

/// Redraws `<dir>/learning_curves.png` from `<dir>/train.log` (nothing without validation lines).
pub fn write(dir: &Path) -> Result<()> {
    let log = std::fs::read_to_string(dir.join("train.log")).unwrap_or_default();
    let s = series(&log);
    if s.is_empty() {
        return Ok(());
    }
    crate::io::image::write_rgb(dir.join("learning_curves.png"), &draw(&s))
}
