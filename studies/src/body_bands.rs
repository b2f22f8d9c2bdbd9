//! Reading a body's band file (`bodies/NAME_bands.csv`): the fluid force on horizontal bands
//! of the body, as the run wrote it.

use std::path::Path;

/// A body's band loads: the band edges (m) and (t, F per band) rows, F = [F_x, F_y, F_z] (N).
#[derive(Clone, Debug, PartialEq)]
pub struct BandLoads {
    pub edges: Vec<f64>,
    pub rows: Vec<(f64, Vec<[f64; 3]>)>,
}

impl BandLoads {
    /// The file of body `name` in run directory `dir`.
    pub fn read(dir: &Path, name: &str) -> Result<Self, String> {
        let path = dir.join("bodies").join(format!("{name}_bands.csv"));
        let text =
            std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut lines = text.lines();
        let header = lines.next().ok_or(format!("{}: empty", path.display()))?;
        let edges = edges_of(header).ok_or(format!(
            "{}: the header names no bands (`fx_n@lo:hi` columns)",
            path.display()
        ))?;
        let n = edges.len() - 1;
        let mut rows = vec![];
        for (i, l) in lines.enumerate() {
            let v: Result<Vec<f64>, _> = l.split(',').map(|x| x.trim().parse::<f64>()).collect();
            let v = v.map_err(|e| format!("{} line {}: {e}", path.display(), i + 2))?;
            if v.len() != 1 + 3 * n {
                return Err(format!(
                    "{} line {}: {} columns, the header has {}",
                    path.display(),
                    i + 2,
                    v.len(),
                    1 + 3 * n
                ));
            }
            let f = v[1..].chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
            rows.push((v[0], f));
        }
        Ok(BandLoads { edges, rows })
    }

    /// (t, component `c` of the force summed over the bands that lie within [lo, hi]).
    pub fn between(&self, lo: f64, hi: f64, c: usize) -> Vec<(f64, f64)> {
        let tol = 1e-9;
        let within: Vec<usize> = (0..self.edges.len() - 1)
            .filter(|&k| self.edges[k] >= lo - tol && self.edges[k + 1] <= hi + tol)
            .collect();
        self.rows
            .iter()
            .map(|(t, f)| (*t, within.iter().map(|&k| f[k][c]).sum()))
            .collect()
    }
}

/// The band edges from the header's `fx_n@lo:hi` columns.
fn edges_of(header: &str) -> Option<Vec<f64>> {
    let mut edges = vec![];
    for col in header.split(',').filter(|c| c.starts_with("fx_n@")) {
        let (lo, hi) = col.trim_start_matches("fx_n@").split_once(':')?;
        let (lo, hi) = (lo.parse::<f64>().ok()?, hi.parse::<f64>().ok()?);
        if edges.is_empty() {
            edges.push(lo);
        }
        edges.push(hi);
    }
    (edges.len() >= 2).then_some(edges)
}

#[cfg(test)]
mod tests {
    use super::*;
    use mbd::math::DVec3;

    /// What the run writes reads back, and partial sums pick the bands inside the range.
    #[test]
    fn a_band_file_round_trips() {
        let dir = std::env::temp_dir().join(format!("spindrift-bands-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("bodies")).unwrap();
        let edges = [-0.5, 0.0, 0.25];
        let f = [DVec3::new(1.0, 2.0, 3.0), DVec3::new(-4.0, 0.5, 6.0)];
        let text = format!(
            "{}\n{}\n",
            coupling::bands_header(&edges),
            coupling::bands_row(0.01, &f)
        );
        std::fs::write(dir.join("bodies").join("c_bands.csv"), text).unwrap();
        let b = BandLoads::read(&dir, "c").unwrap();
        assert_eq!(b.edges, edges.to_vec());
        assert_eq!(b.rows[0].1[1], [-4.0, 0.5, 6.0]);
        assert_eq!(b.between(-0.5, 0.25, 0), vec![(0.01, -3.0)]);
        assert_eq!(b.between(0.0, 1.0, 2), vec![(0.01, 6.0)]);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
