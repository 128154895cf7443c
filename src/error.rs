//! The one error type for bad input. Every message is written for the person who gave
//! the input: it says what is wrong and, where it helps, what would be right.
//! "No path" is not an error: it is a [`crate::plan::Plan`] with `reachable == false`.

use std::fmt;

/// Largest image side the vision stages accept (pixels).
pub const MAX_IMAGE_SIDE: u32 = 4096;

#[derive(Debug, Clone, PartialEq)]
/// Every error the engine reports; `Display` gives the one-line message the CLI and the app show.
pub enum Error {
    /// The bytes are not an image we can decode (truncated, wrong format, ...).
    ImageDecode(String),
    /// Width or height is zero.
    EmptyImage,
    /// Larger than [`MAX_IMAGE_SIDE`] on a side.
    ImageTooLarge {
        /// Image width in pixels.
        width: u32,
        /// Image height in pixels.
        height: u32,
    },
    /// RGBA buffer length does not match width × height × 4.
    RgbaLength {
        /// width × height × 4.
        expected: u64,
        /// The buffer's length.
        actual: u64,
    },
    /// A detection or planning option is out of range or malformed.
    BadOption {
        /// The option, e.g. `k`.
        name: String,
        /// What is wrong, e.g. `is 0; it must be …`.
        message: String,
    },
    /// The scene is malformed; `field` is a path such as `obstacles[3][1]`.
    BadScene {
        /// The field's path.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// A share link cannot be read.
    BadLink(String),
    /// A map file (PGM, map_server YAML, Moving AI `.map`) is malformed; `what` names the
    /// file part or field, e.g. `map.yaml: resolution` or `row 3`.
    BadMap {
        /// The file part or field.
        what: String,
        /// What is wrong.
        message: String,
    },
    /// An SVG drawing cannot be a map; `element` names it, e.g. `path#wall (line 12)`.
    BadSvg {
        /// The element.
        element: String,
        /// What is wrong.
        message: String,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::ImageDecode(why) => {
                write!(f, "this file is not an image turnpath can read: {why}")
            }
            Error::EmptyImage => write!(f, "the image is empty (zero width or height)"),
            Error::ImageTooLarge { width, height } => write!(
                f,
                "the image is {width}×{height} pixels; the largest turnpath processes is \
                 {MAX_IMAGE_SIDE}×{MAX_IMAGE_SIDE} (scale it down first)"
            ),
            Error::RgbaLength { expected, actual } => write!(
                f,
                "the pixel buffer has {actual} bytes but width × height × 4 is {expected}"
            ),
            Error::BadOption { name, message } => write!(f, "option {name}: {message}"),
            Error::BadScene { field, message } => {
                if field.is_empty() {
                    write!(f, "scene: {message}")
                } else {
                    write!(f, "scene: {field}: {message}")
                }
            }
            Error::BadLink(why) => write!(f, "this share link cannot be opened: {why}"),
            Error::BadMap { what, message } => write!(f, "map: {what}: {message}"),
            Error::BadSvg { element, message } => {
                if element.is_empty() {
                    write!(f, "svg: {message}")
                } else {
                    write!(f, "svg: {element}: {message}")
                }
            }
        }
    }
}

impl std::error::Error for Error {}
