//! Wave input from time series, the way the paper drives its inlet (Yang et al. 2024
//! §3.2, after Yang et al. 2023a,b): in each of several vertical sections, the surface
//! elevation η(t) and the horizontal velocity u(t) at a few fixed heights; u is completed
//! in z by a parabola through the heights, and everything is interpolated linearly in time
//! and between sections.
//!
//! # File layout (CSV, version 1)
//!
//! ```text
//! # Spindrift wave time series v1. Units: s, m, m/s.
//! # Any line whose first non-blank character is '#' is a comment; blank lines are ignored.
//! t,eta@x=-3.0,u@x=-3.0;z=-0.8,u@x=-3.0;z=-0.45,u@x=-3.0;z=-0.1,eta@x=-2.9,u@x=-2.9;z=-0.8,...
//! 0.00,0.0012,0.031,0.035,0.044,0.0011,0.030,...
//! 0.01,...
//! ```
//!
//! - The first non-comment line is the header; fields are separated by commas and may
//!   carry surrounding blanks.
//! - Column 1 is `t` (s), strictly increasing down the file.
//! - Then one block per vertical section, sections in strictly increasing x: first
//!   `eta@x=X` (η in m at that section), then at least three columns `u@x=X;z=Z`
//!   (horizontal velocity in m/s at the fixed height Z, m, from the still-water level),
//!   with the block's X written as the same number and Z strictly increasing.
//! - Every data line has exactly as many fields as the header, all finite numbers.
//!
//! Parse errors name the 1-based line and column, the column's header and the offending
//! text.
//!
//! # Model
//!
//! [`TimeSeriesWave`] implements [`WaveModel`]:
//! - η(x, t): linear in t, then linear in x between the two nearest sections;
//! - u(x, z, t): at each of the two sections, the values at time t (linear in t) at the
//!   three heights nearest z define a parabola (with exactly three heights, the paper's
//!   parabolic fit through them), evaluated at z; then linear in x;
//! - v = w = 0: the paper imposes the horizontal velocity only, finding that imposing w
//!   does not help (Verbrugge et al. 2019);
//! - ∂u/∂t: the slope of the linear time interpolation (piecewise constant in t).
//!
//! Outside the recorded times, and outside the range of sections, values are held at the
//! nearest record (no extrapolation); the parabola is evaluated at any z ≥ −h (below the
//! lowest or above the highest gauge it extrapolates, as the paper's fit does). y is
//! ignored: the record describes a long-crested wave along x.

use crate::error::{positive, WaveError};
use crate::model::WaveModel;
use std::fmt;
use std::path::Path;

/// A time-series file or text could not be read.
#[derive(Debug, Clone, PartialEq)]
pub enum TimeSeriesError {
    /// The file could not be read.
    Io {
        /// Path as given.
        path: String,
        /// The operating system's message.
        message: String,
    },
    /// A header or data field is wrong.
    Syntax {
        /// 1-based line number in the file.
        line: usize,
        /// 1-based column (field) number.
        column: usize,
        /// The column's header (empty if the header itself is missing).
        name: String,
        /// The offending text.
        value: String,
        /// What was expected.
        reason: String,
    },
    /// A model parameter (depth) is invalid.
    Parameter(WaveError),
}

impl fmt::Display for TimeSeriesError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TimeSeriesError::Io { path, message } => write!(f, "cannot read {path}: {message}"),
            TimeSeriesError::Syntax {
                line,
                column,
                name,
                value,
                reason,
            } => {
                write!(f, "line {line}, column {column}")?;
                if !name.is_empty() {
                    write!(f, " ({name})")?;
                }
                write!(f, ": '{value}': {reason}")
            }
            TimeSeriesError::Parameter(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for TimeSeriesError {}

impl From<WaveError> for TimeSeriesError {
    fn from(e: WaveError) -> Self {
        TimeSeriesError::Parameter(e)
    }
}

/// One vertical section: η and u at fixed heights, for every time.
#[derive(Debug, Clone, PartialEq)]
struct Section {
    x: f64,
    heights: Vec<f64>,
    eta: Vec<f64>,
    // time-major: u[i * heights.len() + j] at time i, height j
    u: Vec<f64>,
}

/// Wave kinematics from recorded time series. See the module documentation.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeSeriesWave {
    depth: f64,
    times: Vec<f64>,
    sections: Vec<Section>,
}

fn syntax(
    line: usize,
    column: usize,
    name: &str,
    value: &str,
    reason: impl Into<String>,
) -> TimeSeriesError {
    TimeSeriesError::Syntax {
        line,
        column,
        name: name.to_string(),
        value: value.to_string(),
        reason: reason.into(),
    }
}

/// Parses "eta@x=X" or "u@x=X;z=Z" into (is_eta, X, Z).
fn parse_column(field: &str) -> Option<(bool, f64, f64)> {
    if let Some(x) = field.strip_prefix("eta@x=") {
        return x
            .trim()
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .map(|x| (true, x, 0.0));
    }
    let rest = field.strip_prefix("u@x=")?;
    let (x, z) = rest.split_once(";z=")?;
    let x: f64 = x.trim().parse().ok()?;
    let z: f64 = z.trim().parse().ok()?;
    (x.is_finite() && z.is_finite()).then_some((false, x, z))
}

/// The error for a section closed with too few heights for the parabola.
fn too_few_heights(sec: &Section) -> String {
    format!(
        "section x = {} has {} velocity heights; at least 3 are needed for the parabolic fit",
        sec.x,
        sec.heights.len()
    )
}

/// The sections the header's columns after `t` declare, with their heights and no data yet.
fn parse_header(
    hline: usize,
    header: &str,
    names: &[&str],
    depth: f64,
) -> Result<Vec<Section>, TimeSeriesError> {
    if names[0] != "t" {
        return Err(syntax(
            hline,
            1,
            "",
            names[0],
            "the first column must be 't'",
        ));
    }
    let mut sections: Vec<Section> = Vec::new();
    for (c, name) in names.iter().enumerate().skip(1) {
        let col = c + 1;
        let Some((is_eta, x, z)) = parse_column(name) else {
            return Err(syntax(
                hline,
                col,
                "",
                name,
                "expected 'eta@x=<m>' or 'u@x=<m>;z=<m>'",
            ));
        };
        if is_eta {
            open_section(&mut sections, x, (hline, col, name))?;
        } else {
            add_height(&mut sections, x, z, depth, (hline, col, name))?;
        }
    }
    match sections.last() {
        None => Err(syntax(
            hline,
            names.len(),
            "",
            header,
            "no section columns after 't'",
        )),
        Some(s) if s.heights.len() < 3 => Err(syntax(
            hline,
            names.len(),
            "",
            names[names.len() - 1],
            too_few_heights(s),
        )),
        _ => Ok(sections),
    }
}

/// Where a header field sits, for its error: (line, column, field).
type HeaderAt<'a> = (usize, usize, &'a str);

/// Starts the section of an `eta@x=X` column, once the previous one is complete.
fn open_section(
    sections: &mut Vec<Section>,
    x: f64,
    (hline, col, name): HeaderAt,
) -> Result<(), TimeSeriesError> {
    if let Some(last) = sections.last() {
        if last.heights.len() < 3 {
            return Err(syntax(hline, col, "", name, too_few_heights(last)));
        }
        if x <= last.x {
            return Err(syntax(
                hline,
                col,
                "",
                name,
                format!(
                    "sections must be in strictly increasing x (previous x = {})",
                    last.x
                ),
            ));
        }
    }
    sections.push(Section {
        x,
        heights: Vec::new(),
        eta: Vec::new(),
        u: Vec::new(),
    });
    Ok(())
}

/// Adds the height of a `u@x=X;z=Z` column to its section.
fn add_height(
    sections: &mut [Section],
    x: f64,
    z: f64,
    depth: f64,
    (hline, col, name): HeaderAt,
) -> Result<(), TimeSeriesError> {
    let Some(sec) = sections.last_mut() else {
        return Err(syntax(
            hline,
            col,
            "",
            name,
            "a velocity column must follow its section's 'eta@x=' column",
        ));
    };
    if x != sec.x {
        return Err(syntax(
            hline,
            col,
            "",
            name,
            format!("x differs from its section's eta column (x = {})", sec.x),
        ));
    }
    if let Some(&zl) = sec.heights.last() {
        if z <= zl {
            return Err(syntax(
                hline,
                col,
                "",
                name,
                format!("heights must increase within a section (previous z = {zl})"),
            ));
        }
    }
    if z < -depth {
        return Err(syntax(
            hline,
            col,
            "",
            name,
            format!("height below the bed (depth {depth} m)"),
        ));
    }
    sec.heights.push(z);
    Ok(())
}

/// Reads the data lines into `sections`; returns the times.
fn read_rows<'a>(
    lines: impl Iterator<Item = (usize, &'a str)>,
    names: &[&str],
    sections: &mut [Section],
) -> Result<Vec<f64>, TimeSeriesError> {
    let mut times: Vec<f64> = Vec::new();
    let mut row = Vec::with_capacity(names.len());
    for (line, text) in lines {
        row.clear();
        let fields = parse_row(line, text, names, &mut row)?;
        if let Some(&tl) = times.last() {
            if row[0] <= tl {
                return Err(syntax(
                    line,
                    1,
                    "t",
                    fields[0],
                    format!("time must increase (previous t = {tl})"),
                ));
            }
        }
        times.push(row[0]);
        let mut c = 1;
        for sec in sections.iter_mut() {
            sec.eta.push(row[c]);
            c += 1;
            for _ in 0..sec.heights.len() {
                sec.u.push(row[c]);
                c += 1;
            }
        }
    }
    Ok(times)
}

/// Splits one data line into `row`, checking its field count and that every field is a
/// finite number; returns the fields' text.
fn parse_row<'a>(
    line: usize,
    text: &'a str,
    names: &[&str],
    row: &mut Vec<f64>,
) -> Result<Vec<&'a str>, TimeSeriesError> {
    let fields: Vec<&str> = text.split(',').map(str::trim).collect();
    if fields.len() != names.len() {
        let (col, value) = if fields.len() > names.len() {
            (names.len() + 1, fields[names.len()])
        } else {
            (fields.len(), fields[fields.len() - 1])
        };
        return Err(syntax(
            line,
            col,
            names.get(col - 1).copied().unwrap_or(""),
            value,
            format!("{} fields, the header has {}", fields.len(), names.len()),
        ));
    }
    for (c, f) in fields.iter().enumerate() {
        match f.parse::<f64>() {
            Ok(v) if v.is_finite() => row.push(v),
            _ => return Err(syntax(line, c + 1, names[c], f, "not a finite number")),
        }
    }
    Ok(fields)
}

impl TimeSeriesWave {
    /// Reads a time-series file (layout in the module documentation); `depth` (m) is the
    /// water depth at the sections.
    pub fn from_path(path: impl AsRef<Path>, depth: f64) -> Result<Self, TimeSeriesError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| TimeSeriesError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::from_csv(&text, depth)
    }

    /// Parses time-series text (layout in the module documentation).
    pub fn from_csv(text: &str, depth: f64) -> Result<Self, TimeSeriesError> {
        let depth = positive("depth", depth)?;
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let (hline, header) = lines.next().ok_or_else(|| {
            syntax(
                1,
                1,
                "",
                "",
                "no header line (expected 't,eta@x=...,u@x=...;z=...')",
            )
        })?;
        let names: Vec<&str> = header.split(',').map(str::trim).collect();
        let mut sections = parse_header(hline, header, &names, depth)?;
        let times = read_rows(lines, &names, &mut sections)?;
        if times.is_empty() {
            return Err(syntax(
                hline + 1,
                1,
                "t",
                "",
                "no data lines after the header",
            ));
        }
        Ok(Self {
            depth,
            times,
            sections,
        })
    }

    /// Samples any wave model into a time series at sections `xs` (strictly increasing),
    /// heights `heights` (≥ 3, strictly increasing, same at every section) and `times`
    /// (strictly increasing), at y = 0: the paper's inlet input made from a theory.
    pub fn sample<W: WaveModel + ?Sized>(
        model: &W,
        xs: &[f64],
        heights: &[f64],
        times: &[f64],
    ) -> Result<Self, WaveError> {
        let increasing =
            |v: &[f64]| v.windows(2).all(|w| w[1] > w[0]) && v.iter().all(|x| x.is_finite());
        if xs.is_empty() || !increasing(xs) {
            return Err(WaveError::new(
                "sections",
                xs.len() as f64,
                "non-empty, finite, strictly increasing",
            ));
        }
        if heights.len() < 3 || !increasing(heights) {
            return Err(WaveError::new(
                "heights",
                heights.len() as f64,
                "at least 3, finite, strictly increasing",
            ));
        }
        if times.is_empty() || !increasing(times) {
            return Err(WaveError::new(
                "times",
                times.len() as f64,
                "non-empty, finite, strictly increasing",
            ));
        }
        let sections = xs
            .iter()
            .map(|&x| {
                let mut eta = Vec::with_capacity(times.len());
                let mut u = Vec::with_capacity(times.len() * heights.len());
                for &t in times {
                    eta.push(model.elevation(x, 0.0, t));
                    for &z in heights {
                        u.push(model.velocity(x, 0.0, z, t)[0]);
                    }
                }
                Section {
                    x,
                    heights: heights.to_vec(),
                    eta,
                    u,
                }
            })
            .collect();
        Ok(Self {
            depth: model.depth(),
            times: times.to_vec(),
            sections,
        })
    }

    /// The record as CSV text in the layout of the module documentation (numbers printed
    /// so that they parse back bit for bit).
    pub fn to_csv(&self) -> String {
        let mut s = String::from("# Spindrift wave time series v1. Units: s, m, m/s.\nt");
        for sec in &self.sections {
            s.push_str(&format!(",eta@x={:?}", sec.x));
            for z in &sec.heights {
                s.push_str(&format!(",u@x={:?};z={:?}", sec.x, z));
            }
        }
        s.push('\n');
        for (i, t) in self.times.iter().enumerate() {
            s.push_str(&format!("{t:?}"));
            for sec in &self.sections {
                s.push_str(&format!(",{:?}", sec.eta[i]));
                let n = sec.heights.len();
                for v in &sec.u[i * n..(i + 1) * n] {
                    s.push_str(&format!(",{v:?}"));
                }
            }
            s.push('\n');
        }
        s
    }

    /// Recorded times (s).
    pub fn times(&self) -> &[f64] {
        &self.times
    }
    /// Section positions x (m).
    pub fn section_positions(&self) -> Vec<f64> {
        self.sections.iter().map(|s| s.x).collect()
    }
    /// Velocity heights z (m) of section `i`.
    pub fn heights(&self, i: usize) -> &[f64] {
        &self.sections[i].heights
    }

    /// Bracketing indices and weight of `value` in the increasing `grid`; strictly outside
    /// the grid the end value is held (both indices equal).
    fn bracket(grid: &[f64], value: f64) -> (usize, usize, f64) {
        let n = grid.len();
        if n == 1 || value < grid[0] {
            return (0, 0, 0.0);
        }
        if value > grid[n - 1] {
            return (n - 1, n - 1, 0.0);
        }
        let i = (grid.partition_point(|&g| g <= value) - 1).min(n - 2);
        (i, i + 1, (value - grid[i]) / (grid[i + 1] - grid[i]))
    }

    /// Time bracket: (i0, i1, weight, 1/Δt or 0 outside the record).
    fn time_bracket(&self, t: f64) -> (usize, usize, f64, f64) {
        let (i0, i1, w) = Self::bracket(&self.times, t);
        let inv = if i1 > i0 {
            1.0 / (self.times[i1] - self.times[i0])
        } else {
            0.0
        };
        (i0, i1, w, inv)
    }

    fn section_bracket(&self, x: f64) -> (usize, usize, f64) {
        let n = self.sections.len();
        if n == 1 || x < self.sections[0].x {
            return (0, 0, 0.0);
        }
        if x > self.sections[n - 1].x {
            return (n - 1, n - 1, 0.0);
        }
        let i = (self.sections.partition_point(|s| s.x <= x) - 1).min(n - 2);
        (
            i,
            i + 1,
            (x - self.sections[i].x) / (self.sections[i + 1].x - self.sections[i].x),
        )
    }

    /// Parabola through the three heights of `sec` nearest z, with nodal values from
    /// `value(j)`, evaluated at z (Lagrange form).
    fn parabola(sec: &Section, z: f64, value: impl Fn(usize) -> f64) -> f64 {
        let h = &sec.heights;
        let j = h
            .partition_point(|&zz| zz < z)
            .saturating_sub(1)
            .min(h.len() - 3);
        // choose the window [j, j+2] whose middle node is nearest z
        let j = if j + 3 < h.len() && (z - h[j]).abs() > (h[j + 3] - z).abs() {
            j + 1
        } else {
            j
        };
        let (z0, z1, z2) = (h[j], h[j + 1], h[j + 2]);
        let l0 = (z - z1) * (z - z2) / ((z0 - z1) * (z0 - z2));
        let l1 = (z - z0) * (z - z2) / ((z1 - z0) * (z1 - z2));
        let l2 = (z - z0) * (z - z1) / ((z2 - z0) * (z2 - z1));
        l0 * value(j) + l1 * value(j + 1) + l2 * value(j + 2)
    }

    fn section_u(&self, s: usize, z: f64, tb: (usize, usize, f64, f64), rate: bool) -> f64 {
        let sec = &self.sections[s];
        let n = sec.heights.len();
        let (i0, i1, w, inv) = tb;
        Self::parabola(sec, z, |j| {
            let (a, b) = (sec.u[i0 * n + j], sec.u[i1 * n + j]);
            if rate {
                (b - a) * inv
            } else {
                a + w * (b - a)
            }
        })
    }

    fn horizontal(&self, x: f64, z: f64, t: f64, rate: bool) -> f64 {
        let z = z.max(-self.depth);
        let tb = self.time_bracket(t);
        let (s0, s1, wx) = self.section_bracket(x);
        let a = self.section_u(s0, z, tb, rate);
        if s1 == s0 {
            return a;
        }
        a + wx * (self.section_u(s1, z, tb, rate) - a)
    }
}

impl WaveModel for TimeSeriesWave {
    fn depth(&self) -> f64 {
        self.depth
    }

    fn elevation(&self, x: f64, _y: f64, t: f64) -> f64 {
        let (i0, i1, w, _) = self.time_bracket(t);
        let at = |s: usize| {
            let e = &self.sections[s].eta;
            e[i0] + w * (e[i1] - e[i0])
        };
        let (s0, s1, wx) = self.section_bracket(x);
        let a = at(s0);
        if s1 == s0 {
            a
        } else {
            a + wx * (at(s1) - a)
        }
    }

    fn velocity(&self, x: f64, _y: f64, z: f64, t: f64) -> [f64; 3] {
        [self.horizontal(x, z, t, false), 0.0, 0.0]
    }

    // Sections stand along x: the record is the same across the width.
    fn varies_along_y(&self) -> bool {
        false
    }

    fn acceleration(&self, x: f64, _y: f64, z: f64, t: f64) -> [f64; 3] {
        [self.horizontal(x, z, t, true), 0.0, 0.0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::focused::FocusedGroup;
    use crate::Order;

    /// A field that the interpolation must reproduce exactly: linear in t and x,
    /// quadratic in z.
    struct Exact;
    impl WaveModel for Exact {
        fn depth(&self) -> f64 {
            1.0
        }
        fn elevation(&self, x: f64, _y: f64, t: f64) -> f64 {
            0.01 + 0.02 * t - 0.03 * x + 0.004 * x * t
        }
        fn velocity(&self, x: f64, _y: f64, z: f64, t: f64) -> [f64; 3] {
            let prof = 0.5 + 0.3 * z + 0.2 * z * z;
            [prof * (1.0 + 0.1 * t) * (2.0 + 0.5 * x), 0.0, 0.0]
        }
    }

    fn grid(a: f64, b: f64, n: usize) -> Vec<f64> {
        (0..n)
            .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
            .collect()
    }

    #[test]
    fn reproduces_fields_it_can_represent_exactly() {
        // Reference: the interpolants' exactness. Linear interpolation is exact for fields
        // linear in t and x (bilinear t·x terms too, within one cell), a parabola for
        // quadratic profiles, so any error beyond rounding is a bug. 1e-13.
        let ts = TimeSeriesWave::sample(
            &Exact,
            &[-3.0, -2.9, -2.8],
            &[-0.8, -0.45, -0.1],
            &grid(0.0, 2.0, 21),
        )
        .unwrap();
        for &(x, z, t) in &[
            (-2.95, -0.3, 0.33),
            (-2.81, -0.95, 1.77),
            (-3.0, 0.05, 0.0),
            (-2.9, -0.6, 1.0),
        ] {
            let (a, b) = (
                ts.velocity(x, 0.0, z, t)[0],
                Exact.velocity(x, 0.0, z, t)[0],
            );
            assert!((a - b).abs() < 1e-13, "u at {x} {z} {t}: {a} {b}");
            let (a, b) = (ts.elevation(x, 0.0, t), Exact.elevation(x, 0.0, t));
            assert!((a - b).abs() < 1e-13, "η: {a} {b}");
            let dudt = (Exact.velocity(x, 0.0, z, t + 1e-3)[0]
                - Exact.velocity(x, 0.0, z, t - 1e-3)[0])
                / 2e-3;
            assert!((ts.acceleration(x, 0.0, z, t)[0] - dudt).abs() < 1e-10);
        }
        // held outside the record and the sections
        assert_eq!(
            ts.elevation(-5.0, 0.0, -1.0),
            Exact.elevation(-3.0, 0.0, 0.0)
        );
        assert_eq!(ts.acceleration(-2.9, 0.0, -0.5, 9.0)[0], 0.0);
    }

    #[test]
    fn csv_round_trip_is_exact() {
        // Reference: Rust's `{:?}` float formatting is shortest-round-trip, so writing and
        // reading back must give bit-identical data.
        let g = FocusedGroup::builder(0.098, 1.2, 1.0)
            .order(Order::Linear)
            .components(32)
            .build()
            .unwrap();
        let ts = TimeSeriesWave::sample(
            &g,
            &[-3.0, -2.95],
            &[-0.8, -0.5, -0.25, -0.1],
            &grid(-5.0, 5.0, 101),
        )
        .unwrap();
        let text = ts.to_csv();
        let back = TimeSeriesWave::from_csv(&text, 1.0).unwrap();
        assert_eq!(back, ts);
        assert!(text
            .lines()
            .nth(1)
            .unwrap()
            .starts_with("t,eta@x=-3.0,u@x=-3.0;z=-0.8,"));
    }

    #[test]
    fn parabolic_fit_error_on_a_focused_group() {
        // Reference: the focused group evaluated directly. This measures the paper's inlet
        // method (3 heights, parabola, Δt = 0.01 s): the linear T14BR2 group at the inlet
        // x = −3 m, heights −0.8, −0.45, −0.1 m. The profile cosh(k(z+h)) of the peak
        // component (kh = 2.1) is not a parabola, and the group's short components
        // (up to k h ≈ 8) even less: between the gauges the fit error measured here is
        // 3.1 % of the peak velocity (asserted < 4 %), while at a gauge only the time
        // interpolation is left (Δt = 0.01 s: (ωΔt)²/8 ≈ 2.5e-4; asserted < 0.05 %).
        let g = FocusedGroup::builder(0.144, 1.4, 1.0)
            .order(Order::Linear)
            .components(64)
            .build()
            .unwrap();
        let times = grid(-8.0, 2.0, 1001);
        let ts = TimeSeriesWave::sample(&g, &[-3.0], &[-0.8, -0.45, -0.1], &times).unwrap();
        let mut peak: f64 = 0.0;
        let mut worst_between: f64 = 0.0;
        let mut worst_at: f64 = 0.0;
        let mut t = -8.0;
        while t < 2.0 {
            for z in [-0.7, -0.6, -0.3, -0.2] {
                let d = g.velocity(-3.0, 0.0, z, t)[0];
                peak = peak.max(d.abs());
                worst_between = worst_between.max((ts.velocity(-3.0, 0.0, z, t)[0] - d).abs());
            }
            let d = g.velocity(-3.0, 0.0, -0.45, t)[0];
            worst_at = worst_at.max((ts.velocity(-3.0, 0.0, -0.45, t)[0] - d).abs());
            t += 0.0037;
        }
        println!("inlet fit: peak u {peak:.4} m/s, worst error between gauges {worst_between:.2e}, at a gauge {worst_at:.2e}");
        assert!(worst_between < 0.04 * peak);
        assert!(worst_at < 5e-4 * peak);
    }

    fn err(text: &str) -> String {
        TimeSeriesWave::from_csv(text, 1.0).unwrap_err().to_string()
    }

    #[test]
    fn errors_name_line_column_and_value() {
        let head = "t,eta@x=0,u@x=0;z=-0.8,u@x=0;z=-0.5,u@x=0;z=-0.2";
        let e = err(&format!("# c\n{head}\n0,0,0,0,0\n0.1,0,0,abc,0\n"));
        assert_eq!(
            e,
            "line 4, column 4 (u@x=0;z=-0.5): 'abc': not a finite number"
        );
        let e = err(&format!("{head}\n0,0,0,0,0\n0,0,0,0,0\n"));
        assert!(
            e.starts_with("line 3, column 1 (t): '0': time must increase"),
            "{e}"
        );
        let e = err(&format!("{head}\n0,0,0,0\n"));
        assert!(e.starts_with("line 2, column 4"), "{e}");
        let e = err("t,eta@x=0,u@x=0;z=-0.8,u@x=0;z=-0.5\n0,0,0,0\n");
        assert!(e.contains("at least 3"), "{e}");
        let e = err("t,eta@x=0,u@x=0;z=-0.8,u@x=0;z=-0.9,u@x=0;z=-0.2\n");
        assert!(
            e.starts_with("line 1, column 4") && e.contains("increase"),
            "{e}"
        );
        let e = err("time,eta@x=0\n");
        assert!(e.contains("'time'") && e.contains("first column"), "{e}");
        let e = err("t,eta@x=0,v@x=0;z=-0.8\n");
        assert!(
            e.starts_with("line 1, column 3") && e.contains("'v@x=0;z=-0.8'"),
            "{e}"
        );
        let e = err(&format!("{head}\n0,0,0,nan,0\n"));
        assert!(e.contains("'nan'"), "{e}");
        let e = err(&format!("{head}\n"));
        assert!(e.contains("no data lines"), "{e}");
        let e = err(&format!(
            "{head},eta@x=-1,u@x=-1;z=-0.8,u@x=-1;z=-0.5,u@x=-1;z=-0.2\n"
        ));
        assert!(e.contains("strictly increasing x"), "{e}");
        assert!(TimeSeriesWave::from_path("/nonexistent/file.csv", 1.0)
            .unwrap_err()
            .to_string()
            .contains("cannot read"));
    }
}
