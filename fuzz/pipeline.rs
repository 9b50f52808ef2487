// The whole pipeline in memory on one design text, shared by `tests/fuzz.rs` (proptest) and
// the cargo-fuzz target `fuzz/fuzz_targets/design.rs` (both `include!` it): parse -> build ->
// report -> interchange exports -> plottable check -> plan (split .. order) -> render (DXF,
// HPGL, PDF). Every input must give a typed error or finite output; a panic is a failure.

/// Runs every stage the input gets through; true when it reached the writers.
pub fn pipeline(text: &str) -> bool {
    use std::path::Path;
    use tuckplot::plot::{Format, PlotOptions};
    use tuckplot::{ModelOptions, profile};

    let Ok(design) = tuckplot::design::parse(Path::new("fuzz.toml"), text) else {
        return false;
    };
    let Ok(model) = tuckplot::build(&design, &ModelOptions::default()) else {
        return false;
    };
    let report = tuckplot::Report::new(&design, &model).with_segments(&model);
    let json = serde_json::to_string(&report).expect("the report serialises");
    let table = report.to_table(&model);
    assert!(!json.contains("NaN") && !table.contains("NaN"), "{json}");
    let sheet = tuckplot::interchange::Sheet::new(&design.name, &model.pattern);
    for text in [
        tuckplot::interchange::fold(&sheet).expect("finite"),
        tuckplot::interchange::svg(&sheet).expect("finite"),
        tuckplot::interchange::cp(&sheet).expect("finite"),
        tuckplot::interchange::stl(&sheet).expect("finite"),
        tuckplot::preview::folded_obj(&model, &design.name).expect("finite"),
    ] {
        assert!(!text.contains("NaN") && !text.contains("inf"));
    }
    if tuckplot::plot::check_plottable(&model).is_err() {
        return false;
    }
    let options = PlotOptions::new(
        profile::material("polypropylene-0.75mm").unwrap(),
        profile::device("generic-hpgl").unwrap(),
    );
    let segs = tuckplot::plot::segments(&model);
    let Ok(plan) = tuckplot::plot::plan(&segs, &design.name, &options) else {
        return false;
    };
    let files = tuckplot::plot::render(
        &plan,
        &design.name,
        &[Format::Dxf, Format::Hpgl, Format::Pdf],
        &options,
    )
    .expect("a plan renders");
    !files.is_empty()
}

