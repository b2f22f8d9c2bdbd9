//! A measured or designed bed as a height grid (CSV) turned into a sheet of triangles, wound so
//! that its normals point up, into the water.
//!
//! Two layouts, told apart by the first line:
//! - a profile for 2-D scenes, two columns `x, z` (an optional header line of names): a strip
//!   across y from −0.5 to 0.5 m, which a 2-D scene cuts at y = 0;
//! - a grid for 3-D scenes, whose first line names the columns' y values (`x\y, y0, y1, …`; the
//!   first cell is a label) and whose rows are `x, z(x, y0), z(x, y1), …`.
//!
//! x (and y) must increase strictly. Lines starting with `#` are comments.

use super::{MeshError, Triangles};

pub fn read(text: &str) -> Result<Triangles, MeshError> {
    let rows: Vec<(usize, Vec<&str>)> = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'))
        .map(|(i, l)| (i, l.split(',').map(str::trim).collect()))
        .collect();
    let Some((_, first)) = rows.first() else {
        return Err(MeshError::Format("the height grid holds no rows".into()));
    };
    let labelled = first[0].parse::<f64>().is_err();
    if labelled && first.len() > 2 {
        grid(&rows)
    } else {
        profile(if labelled { &rows[1..] } else { &rows })
    }
}

fn number(line: usize, col: usize, cell: &str) -> Result<f64, MeshError> {
    cell.parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| {
            MeshError::Format(format!(
                "line {line}, column {}: {cell:?} is not a number",
                col + 1
            ))
        })
}

fn increasing(what: &str, v: &[(usize, f64)]) -> Result<(), MeshError> {
    for w in v.windows(2) {
        if w[1].1 <= w[0].1 {
            return Err(MeshError::Format(format!(
                "line {}: {what} = {} does not increase on {} (it must increase strictly)",
                w[1].0, w[1].1, w[0].1
            )));
        }
    }
    if v.len() < 2 {
        return Err(MeshError::Format(format!(
            "at least two values of {what} are needed"
        )));
    }
    Ok(())
}

fn profile(rows: &[(usize, Vec<&str>)]) -> Result<Triangles, MeshError> {
    let mut pts = vec![];
    for (line, cells) in rows {
        if cells.len() != 2 {
            return Err(MeshError::Format(format!(
                "line {line}: a profile has two columns, x and z; found {}",
                cells.len()
            )));
        }
        pts.push((
            *line,
            number(*line, 0, cells[0])?,
            number(*line, 1, cells[1])?,
        ));
    }
    let xs: Vec<(usize, f64)> = pts.iter().map(|p| (p.0, p.1)).collect();
    increasing("x", &xs)?;
    let mut t = Triangles::default();
    for &(_, x, z) in &pts {
        t.vertices.push([x, -0.5, z]);
        t.vertices.push([x, 0.5, z]);
    }
    for i in 0..pts.len() as u32 - 1 {
        let (a, b, c, d) = (2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1);
        t.faces.push([a, b, c]);
        t.faces.push([a, c, d]);
    }
    Ok(t)
}

fn grid(rows: &[(usize, Vec<&str>)]) -> Result<Triangles, MeshError> {
    let (line0, head) = &rows[0];
    let ys: Vec<(usize, f64)> = head[1..]
        .iter()
        .enumerate()
        .map(|(k, c)| number(*line0, k + 1, c).map(|v| (*line0, v)))
        .collect::<Result<_, _>>()?;
    increasing("y", &ys)?;
    let mut xs = vec![];
    let mut t = Triangles::default();
    for (line, cells) in &rows[1..] {
        if cells.len() != ys.len() + 1 {
            return Err(MeshError::Format(format!(
                "line {line}: {} columns, the header has {} (x, then one z per y)",
                cells.len(),
                ys.len() + 1
            )));
        }
        let x = number(*line, 0, cells[0])?;
        xs.push((*line, x));
        for (k, &(_, y)) in ys.iter().enumerate() {
            t.vertices.push([x, y, number(*line, k + 1, cells[k + 1])?]);
        }
    }
    increasing("x", &xs)?;
    let ny = ys.len() as u32;
    let at = |i: u32, j: u32| i * ny + j;
    for i in 0..xs.len() as u32 - 1 {
        for j in 0..ny - 1 {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            t.faces.push([a, b, c]);
            t.faces.push([a, c, d]);
        }
    }
    Ok(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_profile_and_a_grid_face_up() {
        let up = |t: &Triangles| {
            t.faces.iter().all(|f| {
                let [a, b, c] = f.map(|i| t.vertices[i as usize]);
                let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
                let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
                u[0] * v[1] - u[1] * v[0] > 0.0
            })
        };
        let p = read("x, z\n0, 0\n1, 0.05\n# a comment\n2, 0.1\n").unwrap();
        assert_eq!((p.vertices.len(), p.faces.len()), (6, 4));
        assert!(up(&p));
        let g = read("x\\y, 0, 0.5, 1\n0, 0, 0, 0\n1, 0.1, 0.1, 0.2\n").unwrap();
        assert_eq!((g.vertices.len(), g.faces.len()), (6, 4));
        assert!(up(&g));
    }

    #[test]
    fn bad_grids_name_the_line() {
        let e = read("0, 0\n1, x\n").unwrap_err().to_string();
        assert!(e.contains("line 2, column 2"), "{e}");
        let e = read("0, 0\n1, 0\n0.5, 0\n").unwrap_err().to_string();
        assert!(e.contains("line 3") && e.contains("increase"), "{e}");
        let e = read("x\\y, 0, 1\n0, 0, 0\n1, 0\n").unwrap_err().to_string();
        assert!(e.contains("line 3") && e.contains("columns"), "{e}");
    }
}
