//! The page's and the npm package's TypeScript types, generated from the JSON the engine
//! writes (`www/types.gen.d.ts`): each type is the union of the shapes of sample values
//! that the Rust code serialises (its serde field names), so renaming a Rust field changes
//! the file. The test fails while the committed file is stale; `TURNPATH_BLESS=1 cargo
//! test --test wasm_api types` rewrites it, and then `make typecheck` fails wherever the
//! page still uses the old name.
//!
//! Why samples and not a derive (ts-rs, tsify): the JSON views are private structs spread
//! over modules (the plan's, the diagnosis's) and several custom `Serialize`s (`Num`,
//! `Xy`, untagged obstacles); a derive would need an annotation on each, and samples
//! check the bytes that really cross. What samples cannot see is said per field below:
//! which strings are closed sets (their every value is sampled) and which keys a reader
//! may leave out (tried: a key is optional when the reader accepts the sample without it).

mod samples;

use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;

/// An object's keys: each one's shape and how many of the objects seen had it.
type Keys = BTreeMap<String, (Shape, usize)>;

/// Every JSON shape seen at one place: each kind of value present at most once.
#[derive(Default, Clone)]
struct Shape {
    null: bool,
    boolean: bool,
    number: bool,
    /// The strings seen (rendered as literals only for a closed field).
    string: Option<BTreeSet<String>>,
    /// The element shape and the lengths seen.
    array: Option<(Box<Shape>, BTreeSet<usize>)>,
    /// Each key's shape and how many samples had it, and how many objects were seen.
    object: Option<(Keys, usize)>,
}

impl Shape {
    fn of(v: &Value) -> Shape {
        let mut s = Shape::default();
        s.add(v);
        s
    }

    fn add(&mut self, v: &Value) {
        match v {
            Value::Null => self.null = true,
            Value::Bool(_) => self.boolean = true,
            Value::Number(_) => self.number = true,
            Value::String(t) => {
                self.string
                    .get_or_insert_with(BTreeSet::new)
                    .insert(t.clone());
            }
            Value::Array(items) => {
                let (elem, lens) = self
                    .array
                    .get_or_insert_with(|| (Box::default(), BTreeSet::new()));
                lens.insert(items.len());
                for item in items {
                    elem.add(item);
                }
            }
            Value::Object(map) => {
                let (keys, seen) = self.object.get_or_insert_with(|| (BTreeMap::new(), 0));
                *seen += 1;
                for (k, item) in map {
                    let entry = keys.entry(k.clone()).or_default();
                    entry.0.add(item);
                    entry.1 += 1;
                }
            }
        }
    }

    /// A pair `[x, y]`: numbers only, always two.
    fn is_pair(&self) -> bool {
        match &self.array {
            Some((elem, lens)) => {
                lens.iter().all(|&n| n == 2)
                    && elem.number
                    && !(elem.null || elem.boolean)
                    && elem.string.is_none()
                    && elem.array.is_none()
                    && elem.object.is_none()
            }
            None => false,
        }
    }

    fn render(&self, path: &str, rules: &Rules, indent: usize) -> String {
        if let Some(name) = rules.refs.get(path) {
            return name.clone();
        }
        let mut alts = Vec::new();
        if let Some((keys, seen)) = &self.object {
            let pad = "  ".repeat(indent + 1);
            let mut out = String::from("{\n");
            for (k, (shape, count)) in keys {
                let at = format!("{path}.{k}");
                let optional = (*count < *seen || rules.optional.contains(&at))
                    && !rules.required.contains(&at);
                let q = if optional { "?" } else { "" };
                let body = shape.render(&at, rules, indent + 1);
                let _ = writeln!(out, "{pad}{k}{q}: {body};");
            }
            out.push_str(&"  ".repeat(indent));
            out.push('}');
            alts.push(out);
        }
        if self.is_pair() {
            alts.push("Point".into());
        } else if let Some((elem, _)) = &self.array {
            let e = elem.render(&format!("{path}[]"), rules, indent);
            alts.push(if e.contains('|') || e.is_empty() {
                format!("Array<{}>", if e.is_empty() { "never" } else { &e })
            } else {
                format!("{e}[]")
            });
        }
        if let Some(values) = &self.string {
            if rules.closed.contains(path) {
                alts.extend(values.iter().map(|v| Value::from(v.as_str()).to_string()));
            } else {
                alts.push("string".into());
            }
        }
        if self.number {
            alts.push("number".into());
        }
        if self.boolean {
            alts.push("boolean".into());
        }
        if self.null {
            alts.push("null".into());
        }
        alts.join(" | ")
    }
}

/// What the samples alone cannot tell, by path (`Type.key`, `[]` for an element).
#[derive(Default)]
struct Rules {
    /// Strings whose every value the samples hold: rendered as a union of literals.
    closed: BTreeSet<String>,
    /// Keys the engine always writes but its reader does without.
    optional: BTreeSet<String>,
    /// Keys the reader does without but the page's values always have.
    required: BTreeSet<String>,
    /// Values that are another exported type (whose samples they are part of).
    refs: BTreeMap<String, String>,
}

/// Names for parts of the types above, for the page's JSDoc (`import('./types.gen.js').Why`).
const PARTS: &str = "
/** Why there is no path (`why::Why`, the plan's `why`; `Engine.why_json`). */
export type Why = NonNullable<Plan['why']>;
/** A scene's vehicle (`Vehicle`). */
export type Vehicle = NonNullable<Scene['vehicle']>;
/** An obstacle entry: a ring, or `{outer, holes}` with holes (scene version 2 on). */
export type Obstacle = Scene['obstacles'][number];
/** A point `[x, y]` (the engine writes two numbers; the page builds them as arrays too). */
export type Point = [number, number] | number[];
/** A ROS map's frame: origin `[x, y, yaw]` in metres, metres a pixel, height in pixels. */
export type MapFrame = NonNullable<Scene['frame']>;
/** The link's UI state (`ViewSettings`). */
export type UiState = SharedMap['ui'];
/** The detection values the link keeps (the panel's, less its picture kind). */
export type LinkDetect = UiState['detect'];
/** Layer id → shown (`Layers`). */
export type Layers = UiState['layers'];
";

/// One exported type: its name, what it is, and its sample values.
struct Export {
    name: &'static str,
    doc: &'static str,
    samples: Vec<Value>,
}

fn generate(exports: &[Export], rules: &Rules) -> String {
    let mut out = String::from(
        "// Generated by `TURNPATH_BLESS=1 cargo test --test wasm_api types` (tests/types_gen/)\n\
         // from the JSON the engine writes; do not edit: `make typecheck` fails while it is stale.\n\
         // Coordinates in the pixel-area frame (pixel i covers [i, i+1], y down).\n",
    );
    for e in exports {
        let mut shape = Shape::default();
        for s in &e.samples {
            shape.add(s);
        }
        let _ = write!(
            out,
            "\n/** {} */\nexport type {} = {};\n",
            e.doc,
            e.name,
            shape.render(e.name, rules, 0)
        );
    }
    out.push_str(PARTS);
    out
}

/// The file the page imports (and the npm package copies).
const GENERATED: &str = "www/types.gen.d.ts";

#[test]
fn types_gen_d_ts_is_what_the_engine_writes() {
    let (exports, rules) = samples::all();
    let text = generate(&exports, &rules);
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(GENERATED);
    if std::env::var_os("TURNPATH_BLESS").is_some() {
        std::fs::write(&path, &text).expect("write the generated types");
        eprintln!("wrote {GENERATED}");
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == text,
        "{GENERATED} is stale (a field the engine writes changed): run \
         `TURNPATH_BLESS=1 cargo test --test wasm_api types`, then `make typecheck` shows \
         where the page must follow"
    );
}

#[test]
fn a_renamed_field_changes_the_generated_types() {
    let (mut exports, rules) = samples::all();
    let before = generate(&exports, &rules);
    let scene = exports
        .iter_mut()
        .find(|e| e.name == "Scene")
        .expect("Scene");
    for s in &mut scene.samples {
        let obj = s.as_object_mut().expect("scene object");
        if let Some(v) = obj.remove("obstacles") {
            obj.insert("walls".into(), v);
        }
    }
    let after = generate(&exports, &rules);
    assert_ne!(before, after);
    assert!(after.contains("  walls: ") && !after.contains("export type Scene = {\n  obstacles"));
}

#[test]
fn shapes_union_what_they_see() {
    let rules = Rules::default();
    let mut s = Shape::of(&serde_json::json!({"a": [1, 2], "b": null}));
    s.add(&serde_json::json!({"a": [1, 2], "b": "x", "c": true}));
    assert_eq!(
        s.render("T", &rules, 0),
        "{\n  a: Point;\n  b: string | null;\n  c?: boolean;\n}"
    );
    let ring = Shape::of(&serde_json::json!([[[0, 0], [1, 0]], {"outer": [[0, 0]], "holes": []}]));
    assert_eq!(
        ring.render("R", &rules, 0),
        "Array<{\n  holes: Array<never>;\n  outer: Point[];\n} | Point[]>"
    );
}
