//! The share-link codec: a scene and its view settings in a compact, versioned URL hash
//! (`#v1.` + base64url of a deflated binary form). The decoder never panics on any input.
