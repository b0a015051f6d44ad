//! Image arguments: a numpy array of any supported dtype read in place as an [`AnyImage`]
//! (the one dtype dispatch of the bindings), and the image functions' keywords as the
//! core's [`VisionOptions`] and [`Segmentation`].

use super::{as_array, count, detach};
use crate::python::errors::input_error;
use crate::spline::FitOptions;
use crate::vision::{AnyImage, ImageView, PixelFrame, Segmentation, VisionOptions};
use numpy::{PyArray2, PyArrayMethods, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// `pixel_size`: one side for square pixels, or `(along columns, along rows)`.
#[derive(FromPyObject, Clone, Copy)]
pub enum PixelSize {
    /// Square pixels.
    Scalar(f64),
    /// `(x, y)` sizes.
    Pair((f64, f64)),
}

impl PixelSize {
    fn pair(self) -> [f64; 2] {
        match self {
            PixelSize::Scalar(s) => [s, s],
            PixelSize::Pair((a, b)) => [a, b],
        }
    }
}

/// The keyword arguments shared by the image functions.
pub struct VisionArgs {
    pixel_size: Option<PixelSize>,
    origin: Option<(f64, f64)>,
    smoothing: Option<f64>,
    control_points: Option<i64>,
    min_area: i64,
    allow_border: bool,
    max_points: i64,
    split_touching: Option<bool>,
    split_ratio: f64,
}

impl VisionArgs {
    /// The arguments of every image function; the split options are the core's defaults
    /// (the single-object functions take none, see [`VisionArgs::split`]).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        pixel_size: Option<PixelSize>,
        origin: Option<(f64, f64)>,
        smoothing: Option<f64>,
        control_points: Option<i64>,
        min_area: i64,
        allow_border: bool,
        max_points: i64,
    ) -> Self {
        let defaults = VisionOptions::default();
        Self {
            pixel_size,
            origin,
            smoothing,
            control_points,
            min_area,
            allow_border,
            max_points,
            split_touching: defaults.split_touching,
            split_ratio: defaults.split_ratio,
        }
    }

    /// With the split options of the frame functions.
    pub fn split(self, split_touching: Option<bool>, split_ratio: f64) -> Self {
        Self {
            split_touching,
            split_ratio,
            ..self
        }
    }

    /// The core's options (the core validates the values; negative counts are refused here).
    pub fn options(&self) -> PyResult<VisionOptions> {
        let control_points = match self.control_points {
            None => None,
            Some(m) => Some(count(m, "control_points")?),
        };
        let frame = PixelFrame {
            origin: self.origin.map_or([0.0, 0.0], |o| [o.0, o.1]),
            pixel_size: self.pixel_size.map_or([1.0, 1.0], PixelSize::pair),
        };
        frame.validate()?;
        Ok(VisionOptions {
            frame,
            fit: FitOptions {
                control_points,
                smoothing: self.smoothing,
                ..FitOptions::default()
            },
            min_area: count(self.min_area, "min_area")?,
            allow_border: self.allow_border,
            max_points: count(self.max_points, "max_points")?,
            split_touching: self.split_touching,
            split_ratio: self.split_ratio,
        })
    }
}

/// The segmentation keywords. A negative `adaptive_window` is refused as the core refuses
/// any window below 3 pixels.
pub fn segmentation(
    threshold: Option<f64>,
    bright_object: Option<bool>,
    adaptive_window: Option<i64>,
) -> PyResult<Segmentation> {
    let adaptive_window = match adaptive_window {
        None => None,
        Some(w) => Some(usize::try_from(w).map_err(|_| {
            crate::Error::param(
                "adaptive_window",
                format!("must be at least 3 pixels, got {w}"),
            )
        })?),
    };
    Ok(Segmentation {
        threshold,
        bright_object,
        adaptive_window,
    })
}

/// A validated 2-D pixel array of one of the supported dtypes, read in place.
pub enum Pixels<'py> {
    Bool(PyReadonlyArray2<'py, u8>),
    U8(PyReadonlyArray2<'py, u8>),
    U16(PyReadonlyArray2<'py, u16>),
    U32(PyReadonlyArray2<'py, u32>),
    U64(PyReadonlyArray2<'py, u64>),
    I8(PyReadonlyArray2<'py, i8>),
    I16(PyReadonlyArray2<'py, i16>),
    I32(PyReadonlyArray2<'py, i32>),
    I64(PyReadonlyArray2<'py, i64>),
    F32(PyReadonlyArray2<'py, f32>),
    F64(PyReadonlyArray2<'py, f64>),
}

impl Pixels<'_> {
    /// A grey image: (H, W) of any supported dtype, or (H, W, 3) RGB / (H, W, 4) RGBA
    /// turned grey (see [`grey_of`]); a bool image is a mask.
    pub fn image<'py>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Pixels<'py>> {
        pixels(&grey_of(obj, what)?, what)
    }

    /// A mask or label image: (H, W) of any supported dtype.
    pub fn mask<'py>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Pixels<'py>> {
        pixels(obj, what)
    }

    /// The pixels as the core's image of a run-time pixel type (a bool array is a
    /// [`AnyImage::Mask`]).
    pub fn view(&self) -> PyResult<AnyImage<'_>> {
        macro_rules! go {
            ($a:expr, $variant:ident) => {{
                let shape = $a.shape().to_vec();
                let data = $a
                    .as_slice()
                    .map_err(|e| input_error(format!("array: {e}")))?;
                AnyImage::$variant(ImageView::new(data, shape[0], shape[1])?)
            }};
        }
        Ok(match self {
            Pixels::Bool(a) => go!(a, Mask),
            Pixels::U8(a) => go!(a, U8),
            Pixels::U16(a) => go!(a, U16),
            Pixels::U32(a) => go!(a, U32),
            Pixels::U64(a) => go!(a, U64),
            Pixels::I8(a) => go!(a, I8),
            Pixels::I16(a) => go!(a, I16),
            Pixels::I32(a) => go!(a, I32),
            Pixels::I64(a) => go!(a, I64),
            Pixels::F32(a) => go!(a, F32),
            Pixels::F64(a) => go!(a, F64),
        })
    }
}

/// A grey image from a colour one: (H, W, 3) RGB or (H, W, 4) RGBA to the BT.601 luma, in
/// the image's own units (see [`crate::vision::colour`]); other arrays pass unchanged.
fn grey_of<'py>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Bound<'py, PyAny>> {
    let py = obj.py();
    let np = py.import("numpy")?;
    let arr = as_array(obj, what)?;
    let nd: usize = arr.getattr("ndim")?.extract()?;
    if nd != 3 {
        return Ok(arr);
    }
    let shape: Vec<usize> = arr.getattr("shape")?.extract()?;
    let kind: String = arr.getattr("dtype")?.getattr("kind")?.extract()?;
    if !(shape[2] == 3 || shape[2] == 4) || !matches!(kind.as_str(), "u" | "i" | "f" | "b") {
        return Err(input_error(format!(
            "{what}: expected a 2-dimensional (H, W) grey image, or a colour image of shape (H, W, 3) (RGB) or (H, W, 4) (RGBA), got shape {shape:?} and dtype {}; pass a single channel as image[..., k]",
            arr.getattr("dtype")?.str()?
        )));
    }
    let kw = PyDict::new(py);
    kw.set_item("dtype", np.getattr("float64")?)?;
    let f = np.call_method("ascontiguousarray", (arr,), Some(&kw))?;
    let f = f.cast::<numpy::PyArray3<f64>>()?.try_readonly()?;
    let data = f
        .as_slice()
        .map_err(|e| input_error(format!("{what}: {e}")))?;
    let (h, w, c) = (shape[0], shape[1], shape[2]);
    let grey = detach(py, || {
        crate::vision::grey_from_colour(data, h, w, c, crate::vision::ChannelOrder::Rgb)
    })?;
    let flat = numpy::PyArray1::from_vec(py, grey);
    Ok(flat.reshape([h, w])?.into_any())
}

fn pixels<'py>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Pixels<'py>> {
    let py = obj.py();
    let np = py.import("numpy")?;
    let arr = as_array(obj, what)?;
    let nd: usize = arr.getattr("ndim")?.extract()?;
    if nd != 2 {
        let shape = arr.getattr("shape")?.str()?.to_string();
        let hint = if what.contains("mask") || what.contains("labels") {
            "; a colour mask can be read with mask.any(axis=2), one channel with mask[..., 0]"
        } else {
            "; colour images are (H, W, 3) RGB or (H, W, 4) RGBA (OpenCV's BGR: image[..., ::-1])"
        };
        return Err(input_error(format!(
            "{what}: expected a 2-dimensional (H, W) array, got shape {shape}{hint}"
        )));
    }
    let dtype = arr.getattr("dtype")?;
    let kind: String = dtype.getattr("kind")?.extract()?;
    let size: usize = dtype.getattr("itemsize")?.extract()?;
    let contiguous = |a: Bound<'py, PyAny>| np.call_method1("ascontiguousarray", (a,));
    let cast = |a: Bound<'py, PyAny>, to: &str| -> PyResult<Bound<'py, PyAny>> {
        let kw = PyDict::new(py);
        kw.set_item("dtype", np.getattr(to)?)?;
        np.call_method("ascontiguousarray", (a,), Some(&kw))
    };
    macro_rules! read {
        ($variant:ident, $t:ty, $a:expr) => {{
            let a = $a;
            let a = a.cast::<PyArray2<$t>>()?;
            Pixels::$variant(a.try_readonly()?)
        }};
    }
    Ok(match (kind.as_str(), size) {
        ("b", _) => read!(
            Bool,
            u8,
            contiguous(arr)?.call_method1("view", (np.getattr("uint8")?,))?
        ),
        ("u", 1) => read!(U8, u8, contiguous(arr)?),
        ("u", 2) => read!(U16, u16, contiguous(arr)?),
        ("u", 4) => read!(U32, u32, contiguous(arr)?),
        ("u", 8) => read!(U64, u64, contiguous(arr)?),
        ("i", 1) => read!(I8, i8, contiguous(arr)?),
        ("i", 2) => read!(I16, i16, contiguous(arr)?),
        ("i", 4) => read!(I32, i32, contiguous(arr)?),
        ("i", 8) => read!(I64, i64, contiguous(arr)?),
        ("f", 4) => read!(F32, f32, contiguous(arr)?),
        ("f", 8) => read!(F64, f64, contiguous(arr)?),
        ("f", _) => read!(F64, f64, cast(arr, "float64")?),
        _ => {
            let dt = dtype.str()?.to_string();
            return Err(input_error(format!(
                "{what}: expected a bool, integer or float array, got dtype {dt}"
            )));
        }
    })
}
