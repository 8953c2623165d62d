//! The example parts shipped in the repository's `parts/` folder, embedded in the binary so that
//! `suregrasp demo` and `suregrasp parts` work from any directory.

/// One embedded example part file.
pub struct Example {
    /// File stem (also the part's `name`).
    pub name: &'static str,
    /// File name, e.g. `triangle.json`.
    pub file: &'static str,
    /// One-line description.
    pub about: &'static str,
    /// The file's text, exactly as in `parts/`.
    pub text: &'static str,
}

/// Every example part, in the order `suregrasp parts` lists them.
pub const EXAMPLES: &[Example] = &[
    Example {
        name: "triangle",
        file: "triangle.json",
        about: "the triangle of Brost's Figure 23; e2 is stable only for delta < ~94.7",
        text: include_str!("../../../parts/triangle.json"),
    },
    Example {
        name: "square",
        file: "square.json",
        about: "10 x 10 square, central COF, mu 0.25",
        text: include_str!("../../../parts/square.json"),
    },
    Example {
        name: "rectangle",
        file: "rectangle.json",
        about: "20 x 10 rectangle, central COF, mu 0.25",
        text: include_str!("../../../parts/rectangle.json"),
    },
    Example {
        name: "octagon",
        file: "octagon.json",
        about: "regular octagon, radius 10, mu 1.0: push-stable only for 67.5 < delta < 112.5",
        text: include_str!("../../../parts/octagon.json"),
    },
    Example {
        name: "pentagon",
        file: "pentagon.json",
        about: "irregular convex pentagon with an off-centre COF, mu 0.3",
        text: include_str!("../../../parts/pentagon.json"),
    },
    Example {
        name: "l-bracket",
        file: "l-bracket.json",
        about: "non-convex L bracket, 10 x 8, arms 3 wide, COF its area centroid, mu 0.3: analysed as its hull, drawn with its notch",
        text: include_str!("../../../parts/l-bracket.json"),
    },
];

/// How an embedded part is named in messages.
pub fn label(e: &Example) -> String {
    format!("parts/{} (built in)", e.file)
}
