//! The one error type of the crate.
//!
//! Every failure of a public function is a variant of [`Error`], carrying what was wrong
//! and where. "No stable grasp exists" is *not* an error: it is an empty plan or a status.

use thiserror::Error as ThisError;

/// Result alias used throughout the crate.
pub type Result<T> = std::result::Result<T, Error>;

/// Everything that can go wrong in graspar_rs.
///
/// The variants fall into groups that the Python bindings map onto one exception
/// hierarchy (see [`Error::category`]).
#[derive(Debug, Clone, PartialEq, ThisError)]
#[non_exhaustive]
pub enum Error {
    /// An array or argument has the wrong shape or size.
    #[error("{what}: expected {expected}, got {found}")]
    Shape {
        /// Which argument.
        what: String,
        /// The shape that was expected, in words.
        expected: String,
        /// The shape that was found.
        found: String,
    },
    /// A coordinate or value is NaN or infinite.
    #[error("{what}: non-finite value (NaN or infinity) at index {index}")]
    NonFinite {
        /// Which argument.
        what: String,
        /// Index of the first offending element (row for arrays of points).
        index: usize,
    },
    /// A scalar parameter is out of its valid range.
    #[error("invalid parameter {name}: {reason}")]
    Parameter {
        /// Parameter name as the caller spells it.
        name: String,
        /// Why it was rejected.
        reason: String,
    },
    /// Fewer distinct points than a contour needs.
    #[error("contour needs at least {required} distinct points, got {found}")]
    TooFewPoints {
        /// Distinct points found (after merging repeats).
        found: usize,
        /// Minimum required.
        required: usize,
    },
    /// The polygon encloses no area (all points collinear, or area below precision).
    #[error("contour encloses zero area (points are collinear or coincident)")]
    ZeroArea,
    /// The polygon crosses or touches itself.
    #[error("contour self-intersects: segment {first} meets segment {second}")]
    SelfIntersecting {
        /// Index of the first segment (from point `first` to `first + 1`).
        first: usize,
        /// Index of the second segment.
        second: usize,
    },
    /// The fitted spline crosses itself or has a cusp although the input polygon does not
    /// (the detail says where, and what was tried).
    #[error("the fitted spline self-intersects ({detail})")]
    SplineSelfIntersecting {
        /// What was detected.
        detail: String,
    },
    /// A mesh is invalid (indices out of range, no usable triangle, ...).
    #[error("invalid mesh: {reason}")]
    Mesh {
        /// What is wrong.
        reason: String,
    },
    /// An image or mask is unusable (empty, full, object cut by the border, ...).
    #[error("invalid image: {reason}")]
    Image {
        /// What is wrong.
        reason: String,
    },
    /// Contacts are degenerate (coincident, collinear, zero normal, at the grasp centre, ...).
    #[error("degenerate contacts: {reason}")]
    Contacts {
        /// What is wrong.
        reason: String,
    },
    /// A file could not be read or parsed.
    #[error("cannot read {path}: {reason}")]
    File {
        /// The path as given.
        path: String,
        /// The underlying reason.
        reason: String,
    },
    /// An iterative routine hit its iteration cap.
    #[error("{routine} did not finish within its limit of {limit} iterations")]
    IterationLimit {
        /// Which routine.
        routine: String,
        /// The cap that was hit.
        limit: usize,
    },
    /// A numerical computation failed (a singular system where none was expected).
    #[error("numerical failure in {routine}: {reason}")]
    Numerical {
        /// Which routine.
        routine: String,
        /// What happened.
        reason: String,
    },
    /// A triangle refers to a vertex that does not exist.
    #[error(
        "invalid mesh: face {face} refers to vertex {index}, but there are {vertices} vertices"
    )]
    FaceIndex {
        /// Index of the triangle.
        face: usize,
        /// The offending vertex index.
        index: i64,
        /// Number of vertices.
        vertices: usize,
    },
    /// The mesh seen along the view direction covers no area (every triangle is edge-on).
    #[error("the mesh's projection along the view direction has zero area")]
    ZeroProjectedArea,
    /// An error that a saved object carried (the failed fit of an image object), restored
    /// with its category and message.
    #[error("{message}")]
    Saved {
        /// The category of the original error.
        category: ErrorCategory,
        /// The original error's message.
        message: String,
    },
}

/// Coarse grouping of [`Error`] variants, used to map errors onto exception classes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ErrorCategory {
    /// Wrong shape, dtype, non-finite values or a parameter out of range.
    Input,
    /// A contour that cannot be fitted or planned on.
    Contour,
    /// A mesh that cannot be used.
    Mesh,
    /// An image or mask that cannot be used.
    Image,
    /// Degenerate contacts.
    Contacts,
    /// An unreadable file.
    File,
    /// Iteration caps and numerical failures.
    Computation,
}

impl ErrorCategory {
    /// Every category, in declaration order.
    pub const ALL: [ErrorCategory; 7] = [
        ErrorCategory::Input,
        ErrorCategory::Contour,
        ErrorCategory::Mesh,
        ErrorCategory::Image,
        ErrorCategory::Contacts,
        ErrorCategory::File,
        ErrorCategory::Computation,
    ];

    /// `"input"`, `"contour"`, `"mesh"`, `"image"`, `"contacts"`, `"file"` or `"computation"`.
    pub fn as_str(&self) -> &'static str {
        match self {
            ErrorCategory::Input => "input",
            ErrorCategory::Contour => "contour",
            ErrorCategory::Mesh => "mesh",
            ErrorCategory::Image => "image",
            ErrorCategory::Contacts => "contacts",
            ErrorCategory::File => "file",
            ErrorCategory::Computation => "computation",
        }
    }
}

impl Error {
    /// The category of this error (what the caller should fix, or that the fault is ours).
    pub fn category(&self) -> ErrorCategory {
        match self {
            Error::Shape { .. } | Error::NonFinite { .. } | Error::Parameter { .. } => {
                ErrorCategory::Input
            }
            Error::TooFewPoints { .. }
            | Error::ZeroArea
            | Error::SelfIntersecting { .. }
            | Error::SplineSelfIntersecting { .. } => ErrorCategory::Contour,
            Error::Mesh { .. } => ErrorCategory::Mesh,
            Error::Image { .. } => ErrorCategory::Image,
            Error::Contacts { .. } => ErrorCategory::Contacts,
            Error::File { .. } => ErrorCategory::File,
            Error::IterationLimit { .. } | Error::Numerical { .. } => ErrorCategory::Computation,
            Error::FaceIndex { .. } | Error::ZeroProjectedArea => ErrorCategory::Mesh,
            Error::Saved { category, .. } => *category,
        }
    }

    pub(crate) fn param(name: &str, reason: impl Into<String>) -> Self {
        Error::Parameter {
            name: name.to_string(),
            reason: reason.into(),
        }
    }

    pub(crate) fn non_finite(what: &str, index: usize) -> Self {
        Error::NonFinite {
            what: what.to_string(),
            index,
        }
    }

    pub(crate) fn iteration_limit(routine: &str, limit: usize) -> Self {
        Error::IterationLimit {
            routine: routine.to_string(),
            limit,
        }
    }

    pub(crate) fn numerical(routine: &str, reason: impl Into<String>) -> Self {
        Error::Numerical {
            routine: routine.to_string(),
            reason: reason.into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_problem() {
        let e = Error::TooFewPoints {
            found: 3,
            required: 8,
        };
        assert_eq!(
            e.to_string(),
            "contour needs at least 8 distinct points, got 3"
        );
        assert_eq!(e.category(), ErrorCategory::Contour);
        let e = Error::non_finite("points", 4);
        assert!(e.to_string().contains("index 4"));
        assert_eq!(e.category(), ErrorCategory::Input);
    }
}
