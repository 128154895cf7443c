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

impl Error {
    /// The field, option, file part or element the message names (`vehicle.tread_m`,
    /// `k`, `map.yaml: resolution`, `path#wall (line 12)`), or `None` when it names none:
    /// the page marks that field instead of parsing the message.
    pub fn field(&self) -> Option<&str> {
        let field = match self {
            Error::BadOption { name, .. } => name,
            Error::BadScene { field, .. } => field,
            Error::BadMap { what, .. } => what,
            Error::BadSvg { element, .. } => element,
            _ => return None,
        };
        (!field.is_empty()).then_some(field.as_str())
    }

    /// What is wrong with [`Error::field`], without the prefix naming it (`must be
    /// positive`), for a page that shows the field by its own label; `None` without a field.
    pub fn reason(&self) -> Option<&str> {
        self.field()?;
        match self {
            Error::BadOption { message, .. }
            | Error::BadScene { message, .. }
            | Error::BadMap { message, .. }
            | Error::BadSvg { message, .. } => Some(message),
            _ => None,
        }
    }
}

impl std::error::Error for Error {}

#[cfg(test)]
mod tests {
    use super::Error;

    #[test]
    fn an_error_names_its_field_and_the_reason_without_it() {
        let scene = crate::scene::Scene::from_json(
            r#"{"start":[0,0],"goal":[9,9],"obstacles":[[[1,1],[2,2]]]}"#,
        )
        .expect_err("a two-vertex obstacle");
        assert_eq!(scene.field(), Some("obstacles[0]"));
        let reason = scene.reason().expect("a reason");
        assert_eq!(scene.to_string(), format!("scene: obstacles[0]: {reason}"));

        let option = crate::detect::DetectOptions::from_json(r#"{"k":0}"#).expect_err("k = 0");
        assert_eq!(option.field(), Some("k"));
        assert_eq!(
            option.to_string(),
            format!("option k: {}", option.reason().expect("why"))
        );

        let map = crate::scene::ros::parse_yaml("image: a.pgm\nresolution: -1\n")
            .expect_err("a negative resolution");
        let field = map.field().expect("a map field");
        assert!(field.contains("resolution"), "{field}");
        assert!(map.to_string().contains(field));
    }

    #[test]
    fn an_error_naming_nothing_has_no_field() {
        for e in [
            Error::EmptyImage,
            Error::BadLink("truncated".into()),
            Error::BadScene {
                field: String::new(),
                message: "no obstacles".into(),
            },
        ] {
            assert_eq!((e.field(), e.reason()), (None, None), "{e}");
        }
    }
}
