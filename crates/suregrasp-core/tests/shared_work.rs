//! The speed work shares computation between diagrams; it must not change them. Every diagram
//! of [`Analysis::diagrams`] (built together, the plane #1-first pieces computed once) equals
//! the one [`Analysis::diagram`] builds alone, exactly, nominal and under uncertainty (the
//! friction interval is where the shared pieces are the exact outcome sets).
use proptest::prelude::*;
use proptest::test_runner::Config;
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::diagram::DiagramKind;

mod common;
use common::{random_part, random_uncertainty, triangle};

fn same_as_one_by_one(a: &Analysis) -> Result<(), TestCaseError> {
    let all = a.diagrams();
    prop_assert_eq!(all.len(), DiagramKind::ALL.len());
    for (d, k) in all.iter().zip(DiagramKind::ALL) {
        prop_assert_eq!(d, &a.diagram(k), "{}", k.name());
    }
    Ok(())
}

proptest! {
    #![proptest_config(Config { cases: 48, ..Config::default() })]

    #[test]
    fn diagrams_together_equal_diagrams_alone(
        part in random_part(3..10, 0.0..1.0),
        u in random_uncertainty(0.2, 5.0, 20.0, 5.0),
        nominal in any::<bool>(),
    ) {
        let spec = if nominal { Spec::nominal(&part) } else { Spec::under(u) };
        same_as_one_by_one(&Analysis::new(&part, &spec).unwrap())?;
    }
}

#[test]
fn the_triangle_under_figure_3_has_its_squeeze_grasps_either_way() {
    let a = Analysis::new(&triangle(), &Spec::under(common::FIGURE3)).unwrap();
    same_as_one_by_one(&a).unwrap();
    assert_eq!(a.diagrams()[4].regions.len(), 2);
}
