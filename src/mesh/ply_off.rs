//! PLY (ASCII, binary little- and big-endian) and OFF readers: vertex positions and polygon
//! faces, polygons triangulated as fans; every other element and property is read past.
//!
//! Written here rather than taken from a crate: the one established PLY crate has had no
//! release since 2020 and builds with a documentation-testing build dependency, while the
//! part of both formats a triangle mesh needs is small and fully specified.

use crate::error::{Error, Result};
use std::path::Path;

pub(super) type Arrays = (Vec<[f64; 3]>, Vec<[u32; 3]>);

fn bad(path: &Path, reason: impl Into<String>) -> Error {
    Error::File {
        path: path.display().to_string(),
        reason: reason.into(),
    }
}

/// Appends the fan triangulation of one polygon, checking its vertex numbers.
fn push_polygon(path: &Path, poly: &[i64], nv: usize, faces: &mut Vec<[u32; 3]>) -> Result<()> {
    if poly.len() < 3 {
        return Ok(()); // points and edges carry no area
    }
    for &k in poly {
        if k < 0 || k as usize >= nv {
            return Err(bad(
                path,
                format!("a face refers to vertex {k}, the file has {nv} (numbered from 0)"),
            ));
        }
    }
    for k in 1..poly.len() - 1 {
        faces.push([poly[0] as u32, poly[k] as u32, poly[k + 1] as u32]);
    }
    Ok(())
}

fn read_bytes(path: &Path) -> Result<Vec<u8>> {
    if path.is_dir() {
        return Err(bad(path, "is a directory"));
    }
    std::fs::read(path).map_err(|e| bad(path, e.to_string()))
}

/// The first `N` numbers of an OFF line (anything after them is ignored).
fn leading<T: std::str::FromStr + Copy + Default, const N: usize>(
    path: &Path,
    line: &str,
    what: &str,
) -> Result<[T; N]> {
    let mut out = [T::default(); N];
    let mut words = line.split_whitespace();
    for slot in &mut out {
        *slot = words
            .next()
            .and_then(|t| t.parse().ok())
            .ok_or_else(|| bad(path, format!("bad {what} line {line:?}")))?;
    }
    Ok(out)
}

/// Object File Format: `OFF`, counts `nv nf ne`, `nv` lines of `x y z`, `nf` lines of
/// `n i1 … in` (anything after the indices, such as a colour, is ignored); `#` comments.
pub(super) fn read_off(path: &Path) -> Result<Arrays> {
    let bytes = read_bytes(path)?;
    let text = std::str::from_utf8(&bytes)
        .map_err(|_| bad(path, "not a text OFF file (binary OFF is not supported)"))?;
    let mut lines = text
        .lines()
        .map(|l| l.split('#').next().unwrap_or("").trim())
        .filter(|l| !l.is_empty());
    let first = lines.next().ok_or_else(|| bad(path, "empty file"))?;
    let rest_of_first = if let Some(r) = first.strip_prefix("OFF") {
        r.trim()
    } else {
        return Err(bad(
            path,
            format!("not an OFF file: it starts with {first:?}, expected \"OFF\""),
        ));
    };
    let counts_line = if rest_of_first.is_empty() {
        lines
            .next()
            .ok_or_else(|| bad(path, "no vertex and face counts"))?
    } else {
        rest_of_first
    };
    let [nv, nf] = leading::<usize, 2>(path, counts_line, "counts")?;
    let mut vertices = Vec::with_capacity(nv.min(1 << 24));
    for i in 0..nv {
        let line = lines
            .next()
            .ok_or_else(|| bad(path, format!("the file ends at vertex {i} of {nv}")))?;
        vertices.push(leading::<f64, 3>(path, line, "vertex")?);
    }
    let mut faces = Vec::with_capacity(nf.min(1 << 24));
    let mut poly: Vec<i64> = Vec::new();
    for i in 0..nf {
        let line = lines
            .next()
            .ok_or_else(|| bad(path, format!("the file ends at face {i} of {nf}")))?;
        let mut it = line.split_whitespace();
        let n: usize = it
            .next()
            .and_then(|t| t.parse().ok())
            .ok_or_else(|| bad(path, format!("bad face line {line:?}")))?;
        poly.clear();
        for _ in 0..n {
            let k: i64 = it
                .next()
                .and_then(|t| t.parse().ok())
                .ok_or_else(|| bad(path, format!("bad face line {line:?}")))?;
            poly.push(k);
        }
        push_polygon(path, &poly, nv, &mut faces)?;
    }
    Ok((vertices, faces))
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Format {
    Ascii,
    Little,
    Big,
}

#[derive(Clone, Copy, Debug)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn parse(name: &str) -> Option<Self> {
        Some(match name {
            "char" | "int8" => Self::I8,
            "uchar" | "uint8" => Self::U8,
            "short" | "int16" => Self::I16,
            "ushort" | "uint16" => Self::U16,
            "int" | "int32" => Self::I32,
            "uint" | "uint32" => Self::U32,
            "float" | "float32" => Self::F32,
            "double" | "float64" => Self::F64,
            _ => return None,
        })
    }

    fn size(self) -> usize {
        match self {
            Self::I8 | Self::U8 => 1,
            Self::I16 | Self::U16 => 2,
            Self::I32 | Self::U32 | Self::F32 => 4,
            Self::F64 => 8,
        }
    }
}

#[derive(Debug)]
struct Property {
    name: String,
    /// `Some(count type)` for a list property
    list: Option<Scalar>,
    scalar: Scalar,
}

#[derive(Debug)]
struct Element {
    name: String,
    count: usize,
    props: Vec<Property>,
}

/// Reads the values of a PLY body one at a time, as text tokens or binary numbers.
struct Body<'a> {
    format: Format,
    data: &'a [u8],
    pos: usize,
}

impl Body<'_> {
    fn value(&mut self, s: Scalar) -> Option<f64> {
        if self.format == Format::Ascii {
            while self.pos < self.data.len() && self.data[self.pos].is_ascii_whitespace() {
                self.pos += 1;
            }
            let start = self.pos;
            while self.pos < self.data.len() && !self.data[self.pos].is_ascii_whitespace() {
                self.pos += 1;
            }
            return std::str::from_utf8(&self.data[start..self.pos])
                .ok()?
                .parse::<f64>()
                .ok();
        }
        let n = s.size();
        let raw = self.data.get(self.pos..self.pos + n)?;
        self.pos += n;
        let mut b = [0u8; 8];
        b[..n].copy_from_slice(raw);
        if self.format == Format::Big {
            b[..n].reverse();
        }
        Some(match s {
            Scalar::I8 => b[0] as i8 as f64,
            Scalar::U8 => b[0] as f64,
            Scalar::I16 => i16::from_le_bytes([b[0], b[1]]) as f64,
            Scalar::U16 => u16::from_le_bytes([b[0], b[1]]) as f64,
            Scalar::I32 => i32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::U32 => u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::F32 => f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::F64 => f64::from_le_bytes(b),
        })
    }
}

/// The header: format and elements, and where the body starts.
fn ply_header(path: &Path, bytes: &[u8]) -> Result<(Format, Vec<Element>, usize)> {
    let mut pos = 0;
    let mut format = None;
    let mut elements: Vec<Element> = Vec::new();
    let mut first = true;
    loop {
        let end = bytes[pos..]
            .iter()
            .position(|&b| b == b'\n')
            .ok_or_else(|| bad(path, "the PLY header has no end_header line"))?;
        let line = std::str::from_utf8(&bytes[pos..pos + end])
            .map_err(|_| bad(path, "the PLY header is not text"))?
            .trim();
        pos += end + 1;
        if first {
            if line != "ply" {
                return Err(bad(
                    path,
                    format!("not a PLY file: it starts with {line:?}, expected \"ply\""),
                ));
            }
            first = false;
            continue;
        }
        let words: Vec<&str> = line.split_whitespace().collect();
        match words.as_slice() {
            ["end_header"] => break,
            ["format", f, _version] => {
                format = Some(match *f {
                    "ascii" => Format::Ascii,
                    "binary_little_endian" => Format::Little,
                    "binary_big_endian" => Format::Big,
                    other => return Err(bad(path, format!("unknown PLY format {other:?}"))),
                })
            }
            ["comment", ..] | ["obj_info", ..] | [] => {}
            ["element", name, count] => elements.push(Element {
                name: name.to_string(),
                count: count
                    .parse()
                    .map_err(|_| bad(path, format!("bad element line {line:?}")))?,
                props: Vec::new(),
            }),
            ["property", "list", count, item, name] => {
                let (Some(c), Some(s)) = (Scalar::parse(count), Scalar::parse(item)) else {
                    return Err(bad(path, format!("unknown type in {line:?}")));
                };
                elements
                    .last_mut()
                    .ok_or_else(|| bad(path, "a property before any element"))?
                    .props
                    .push(Property {
                        name: name.to_string(),
                        list: Some(c),
                        scalar: s,
                    });
            }
            ["property", ty, name] => {
                let s = Scalar::parse(ty)
                    .ok_or_else(|| bad(path, format!("unknown type in {line:?}")))?;
                elements
                    .last_mut()
                    .ok_or_else(|| bad(path, "a property before any element"))?
                    .props
                    .push(Property {
                        name: name.to_string(),
                        list: None,
                        scalar: s,
                    });
            }
            _ => return Err(bad(path, format!("unreadable PLY header line {line:?}"))),
        }
    }
    let format = format.ok_or_else(|| bad(path, "the PLY header has no format line"))?;
    Ok((format, elements, pos))
}

/// PLY: the `vertex` element's `x`, `y`, `z` and the `face` element's `vertex_indices` (or
/// `vertex_index`) lists; other elements and properties are skipped.
pub(super) fn read_ply(path: &Path) -> Result<Arrays> {
    let bytes = read_bytes(path)?;
    let (format, elements, start) = ply_header(path, &bytes)?;
    let mut body = Body {
        format,
        data: &bytes[start..],
        pos: 0,
    };
    let truncated = |what: &str| bad(path, format!("the PLY body ends inside the {what} element"));
    let mut vertices: Vec<[f64; 3]> = Vec::new();
    let mut faces: Vec<[u32; 3]> = Vec::new();
    let mut have_vertices = false;
    let mut poly: Vec<i64> = Vec::new();
    for el in &elements {
        let xyz: Vec<Option<usize>> = el
            .props
            .iter()
            .map(|p| {
                ["x", "y", "z"]
                    .iter()
                    .position(|&c| c == p.name && p.list.is_none())
            })
            .collect();
        let is_vertex = el.name == "vertex";
        if is_vertex {
            for c in 0..3 {
                if !xyz.contains(&Some(c)) {
                    return Err(bad(path, "the vertex element lacks an x, y or z property"));
                }
            }
            have_vertices = true;
            vertices.reserve(el.count.min(1 << 24));
        }
        let is_face = el.name == "face";
        for _ in 0..el.count {
            let mut v = [0.0; 3];
            for (p, slot) in el.props.iter().zip(&xyz) {
                match p.list {
                    None => {
                        let x = body.value(p.scalar).ok_or_else(|| truncated(&el.name))?;
                        if let (true, Some(c)) = (is_vertex, slot) {
                            v[*c] = x;
                        }
                    }
                    Some(count_type) => {
                        let n = body.value(count_type).ok_or_else(|| truncated(&el.name))?;
                        if !(n >= 0.0 && n.fract() == 0.0) {
                            return Err(bad(path, format!("bad list length {n} in {}", el.name)));
                        }
                        let take =
                            is_face && (p.name == "vertex_indices" || p.name == "vertex_index");
                        poly.clear();
                        for _ in 0..n as usize {
                            let k = body.value(p.scalar).ok_or_else(|| truncated(&el.name))?;
                            if take {
                                poly.push(k as i64);
                            }
                        }
                        if take {
                            if !have_vertices {
                                return Err(bad(path, "faces come before the vertices"));
                            }
                            push_polygon(path, &poly, vertices.len(), &mut faces)?;
                        }
                    }
                }
            }
            if is_vertex {
                vertices.push(v);
            }
        }
    }
    if !have_vertices {
        return Err(bad(path, "the PLY file has no vertex element"));
    }
    Ok((vertices, faces))
}
