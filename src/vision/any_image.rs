//! An image whose pixel type is known only at run time (a numpy dtype, a file's bit depth),
//! and the one rule that tells a mask from a grey image: a `Mask` (bool pixels) is never
//! thresholded.

use super::{
    grey_levels, objects_from_image, objects_from_labels, objects_from_mask, Frame, GreyLevels,
    ImageView, Pixel, Segmentation, VisionOptions,
};
use crate::contour::Contour;
use crate::error::{Error, Result};

/// A grey image or a binary mask of any supported pixel type.
///
/// `Mask` holds bool pixels (as bytes, nonzero is the object): the functions below read it
/// as a mask and ignore the segmentation; every other variant is a grey image.
#[derive(Debug, Clone, Copy)]
pub enum AnyImage<'a> {
    /// A binary mask (a bool image read as bytes).
    Mask(ImageView<'a, u8>),
    /// 8-bit grey levels.
    U8(ImageView<'a, u8>),
    /// 16-bit grey levels.
    U16(ImageView<'a, u16>),
    /// 32-bit unsigned grey levels.
    U32(ImageView<'a, u32>),
    /// 64-bit unsigned grey levels.
    U64(ImageView<'a, u64>),
    /// 8-bit signed grey levels.
    I8(ImageView<'a, i8>),
    /// 16-bit signed grey levels.
    I16(ImageView<'a, i16>),
    /// 32-bit signed grey levels.
    I32(ImageView<'a, i32>),
    /// 64-bit signed grey levels.
    I64(ImageView<'a, i64>),
    /// Single-precision grey levels.
    F32(ImageView<'a, f32>),
    /// Double-precision grey levels.
    F64(ImageView<'a, f64>),
}

/// A function of an image of any pixel type (what a generic closure would be).
pub trait ImageFn {
    /// What it returns.
    type Output;
    /// Calls it on the pixels; `mask` tells whether they are a [`AnyImage::Mask`].
    fn call<T: Pixel>(self, image: &ImageView<'_, T>, mask: bool) -> Self::Output;
}

impl AnyImage<'_> {
    /// `f` of the pixels, whatever their type.
    pub fn apply<F: ImageFn>(&self, f: F) -> F::Output {
        match self {
            Self::Mask(v) => f.call(v, true),
            Self::U8(v) => f.call(v, false),
            Self::U16(v) => f.call(v, false),
            Self::U32(v) => f.call(v, false),
            Self::U64(v) => f.call(v, false),
            Self::I8(v) => f.call(v, false),
            Self::I16(v) => f.call(v, false),
            Self::I32(v) => f.call(v, false),
            Self::I64(v) => f.call(v, false),
            Self::F32(v) => f.call(v, false),
            Self::F64(v) => f.call(v, false),
        }
    }

    /// Whether this is a [`AnyImage::Mask`].
    pub fn is_mask(&self) -> bool {
        matches!(self, Self::Mask(_))
    }

    /// The largest object's contour: [`Contour::from_mask`] for a mask,
    /// [`Contour::from_image`] otherwise.
    ///
    /// # Errors
    /// Those of the function called.
    pub fn contour(&self, seg: &Segmentation, options: &VisionOptions) -> Result<Contour> {
        struct F<'o>(&'o Segmentation, &'o VisionOptions);
        impl ImageFn for F<'_> {
            type Output = Result<Contour>;
            fn call<T: Pixel>(self, v: &ImageView<'_, T>, mask: bool) -> Result<Contour> {
                if mask {
                    Contour::from_mask(v, self.1)
                } else {
                    Contour::from_image(v, self.0, self.1)
                }
            }
        }
        self.apply(F(seg, options))
    }

    /// The largest object's contour, every pixel type read as a mask (nonzero is the
    /// object): [`Contour::from_mask`].
    ///
    /// # Errors
    /// Those of [`Contour::from_mask`].
    pub fn mask_contour(&self, options: &VisionOptions) -> Result<Contour> {
        struct F<'o>(&'o VisionOptions);
        impl ImageFn for F<'_> {
            type Output = Result<Contour>;
            fn call<T: Pixel>(self, v: &ImageView<'_, T>, _mask: bool) -> Result<Contour> {
                Contour::from_mask(v, self.0)
            }
        }
        self.apply(F(options))
    }

    /// Every object: [`objects_from_mask`] for a mask, [`objects_from_image`] otherwise.
    ///
    /// # Errors
    /// Those of the function called.
    pub fn objects(&self, seg: &Segmentation, options: &VisionOptions) -> Result<Frame> {
        struct F<'o>(&'o Segmentation, &'o VisionOptions);
        impl ImageFn for F<'_> {
            type Output = Result<Frame>;
            fn call<T: Pixel>(self, v: &ImageView<'_, T>, mask: bool) -> Result<Frame> {
                if mask {
                    objects_from_mask(v, self.1)
                } else {
                    objects_from_image(v, self.0, self.1)
                }
            }
        }
        self.apply(F(seg, options))
    }

    /// Every object, every pixel type read as a mask: [`objects_from_mask`].
    ///
    /// # Errors
    /// Those of [`objects_from_mask`].
    pub fn mask_objects(&self, options: &VisionOptions) -> Result<Frame> {
        struct F<'o>(&'o VisionOptions);
        impl ImageFn for F<'_> {
            type Output = Result<Frame>;
            fn call<T: Pixel>(self, v: &ImageView<'_, T>, _mask: bool) -> Result<Frame> {
                objects_from_mask(v, self.0)
            }
        }
        self.apply(F(options))
    }

    /// One object per positive label: [`objects_from_labels`]. A mask is refused (it holds
    /// no labels).
    ///
    /// # Errors
    /// [`Error::Shape`] for a mask; those of [`objects_from_labels`].
    pub fn label_objects(&self, options: &VisionOptions) -> Result<Frame> {
        struct F<'o>(&'o VisionOptions);
        impl ImageFn for F<'_> {
            type Output = Result<Frame>;
            fn call<T: Pixel>(self, v: &ImageView<'_, T>, mask: bool) -> Result<Frame> {
                if mask {
                    return Err(Error::Shape {
                        what: "labels".into(),
                        expected:
                            "an integer label image (one label per object, 0 for the background)"
                                .into(),
                        found: "a bool mask; use objects_from_mask for a mask".into(),
                    });
                }
                objects_from_labels(v, self.0)
            }
        }
        self.apply(F(options))
    }

    /// The threshold, polarity and class levels: [`grey_levels`] (a mask's levels are 0
    /// and 1).
    ///
    /// # Errors
    /// Those of [`grey_levels`].
    pub fn grey_levels(&self, seg: &Segmentation) -> Result<GreyLevels> {
        struct F<'o>(&'o Segmentation);
        impl ImageFn for F<'_> {
            type Output = Result<GreyLevels>;
            fn call<T: Pixel>(self, v: &ImageView<'_, T>, _mask: bool) -> Result<GreyLevels> {
                grey_levels(v, self.0)
            }
        }
        self.apply(F(seg))
    }
}
