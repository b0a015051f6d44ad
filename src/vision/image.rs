//! The pixel types of masks and grey images, and a borrowed row-major view of one.

use crate::error::{Error, Result};

/// A pixel type of a mask or grey image.
pub trait Pixel: Copy + Send + Sync + 'static {
    /// Whether the type holds integers (its histogram gets one bin per level).
    const INTEGER: bool;
    /// The grey level.
    fn value(self) -> f64;
    /// Whether the pixel is foreground in a mask (nonzero).
    fn is_set(self) -> bool;
    /// The pixels as bytes when they already are (so a `u8` mask is read in place).
    fn as_bytes(_data: &[Self]) -> Option<&[u8]> {
        None
    }
}

impl Pixel for u8 {
    const INTEGER: bool = true;
    #[inline]
    fn value(self) -> f64 {
        self as f64
    }
    #[inline]
    fn is_set(self) -> bool {
        self != 0
    }
    fn as_bytes(data: &[Self]) -> Option<&[u8]> {
        Some(data)
    }
}

impl Pixel for bool {
    const INTEGER: bool = true;
    #[inline]
    fn value(self) -> f64 {
        self as u8 as f64
    }
    #[inline]
    fn is_set(self) -> bool {
        self
    }
}

macro_rules! pixel {
    ($int:expr; $($t:ty),*) => {$(
        impl Pixel for $t {
            const INTEGER: bool = $int;
            #[inline]
            fn value(self) -> f64 {
                self as f64
            }
            #[inline]
            fn is_set(self) -> bool {
                self != (0 as $t)
            }
        }
    )*};
}
pixel!(true; u16, u32, u64, i8, i16, i32, i64);
pixel!(false; f32, f64);

/// A borrowed row-major image: `height` rows of `width` pixels.
#[derive(Debug, Clone, Copy)]
pub struct ImageView<'a, T> {
    pub(super) data: &'a [T],
    pub(super) height: usize,
    pub(super) width: usize,
}

impl<'a, T: Pixel> ImageView<'a, T> {
    /// Views `data` as `height` rows of `width` pixels (numpy's C order for shape
    /// `(height, width)`).
    ///
    /// # Errors
    /// [`Error::Shape`] if `data.len() != height · width`, [`Error::Image`] for an image
    /// without pixels.
    pub fn new(data: &'a [T], height: usize, width: usize) -> Result<Self> {
        if height.checked_mul(width) != Some(data.len()) {
            return Err(Error::Shape {
                what: "image".into(),
                expected: format!(
                    "{height} x {width} = {} pixels",
                    height.saturating_mul(width)
                ),
                found: format!("{} pixels", data.len()),
            });
        }
        if data.is_empty() {
            return Err(Error::Image {
                reason: format!("the image has no pixels (shape ({height}, {width}))"),
            });
        }
        Ok(Self {
            data,
            height,
            width,
        })
    }

    /// Number of rows.
    pub fn height(&self) -> usize {
        self.height
    }

    /// Number of columns.
    pub fn width(&self) -> usize {
        self.width
    }

    /// The pixels, row-major.
    pub fn data(&self) -> &'a [T] {
        self.data
    }

    /// The pixel at `row`, `col` (both in range).
    #[inline]
    pub fn get(&self, row: usize, col: usize) -> T {
        self.data[row * self.width + col]
    }
}
