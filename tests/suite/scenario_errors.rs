//! Scenario parsing: the default file equals the compiled defaults, an empty file is the default
//! scenario, and malformed files give input errors (exit code 2) naming the key and the line.

use railsafe::scenario::Scenario;

fn err(text: &str) -> (String, i32) {
    let e = Scenario::parse(text, "bad.toml").expect_err("should be rejected");
    (e.to_string(), e.exit_code())
}

fn assert_names(text: &str, key: &str, line: Option<usize>, expect: &str) {
    let (msg, code) = err(text);
    println!("{msg}");
    assert_eq!(code, 2, "{msg}");
    assert!(msg.starts_with("bad.toml"), "{msg}");
    assert!(msg.contains(key), "message should name `{key}`: {msg}");
    if let Some(l) = line {
        assert!(
            msg.contains(&format!("line {l}")),
            "message should name line {l}: {msg}"
        );
    }
    assert!(msg.contains(expect), "message should say `{expect}`: {msg}");
}

#[test]
fn default_file_equals_compiled_defaults_and_empty_file() {
    let builtin = Scenario::builtin();
    let empty = Scenario::parse("", "empty.toml").unwrap();
    let defaults = Scenario::default();
    assert_eq!(builtin.structure, defaults.structure);
    assert_eq!(builtin.train, defaults.train);
    assert_eq!(empty.structure, defaults.structure);
    assert_eq!(empty.train, defaults.train);
}

#[test]
fn wrong_type() {
    assert_names(
        "[structure.deck]\ne = \"stiff\"\n",
        "structure.deck.e",
        Some(2),
        "expected f64",
    );
}

#[test]
fn negative_mass() {
    assert_names(
        "# comment\n[structure.deck]\ntotal_mass_per_length = -13400.0\n",
        "structure.deck.total_mass_per_length",
        Some(3),
        "expected a finite number > 0",
    );
}

#[test]
fn nan_value() {
    assert_names(
        "[structure.pier]\nheight = 10.0\ne = nan\n",
        "structure.pier.e",
        Some(3),
        "got NaN",
    );
}

#[test]
fn missing_key() {
    assert_names(
        "[structure.damping]\nrayleigh = [{ frequency = 0.76 }, { frequency = 1.84, ratio = 0.02 }]\n",
        "structure.damping.rayleigh",
        Some(2),
        "missing field `ratio`",
    );
}

#[test]
fn unknown_keys_and_sections() {
    assert_names(
        "[structure.deck]\nee = 1.0\n",
        "structure.deck.ee",
        Some(2),
        "unknown field `ee`",
    );
    assert_names(
        "[train]\ncars = 2\n[stucture]\n",
        "stucture",
        Some(3),
        "unknown field `stucture`",
    );
}

#[test]
fn bad_values_after_parsing() {
    assert_names(
        "[structure.pier]\nstiffness = \"cracked\"\n",
        "structure.pier.stiffness",
        Some(2),
        "expected \"elastic\"",
    );
    assert_names(
        "[structure.pier]\nstiffness = { factor = 1.5 }\n",
        "structure.pier.stiffness.factor",
        Some(2),
        "expected a number in (0, 1]",
    );
    assert_names(
        "[structure.viaduct]\nspans = 0\n",
        "structure.viaduct.spans",
        Some(2),
        "expected an integer >= 1",
    );
    assert_names(
        "[structure.viaduct]\nspan_length = 20.9\n",
        "structure.viaduct.span_length",
        Some(2),
        "multiple of the sleeper spacing",
    );
    assert_names(
        "[train]\ncars = -1\n",
        "train.cars",
        Some(2),
        "expected usize",
    );
}

#[test]
fn vehicle_overrides() {
    let ok = Scenario::parse("[train.overrides.carbody]\nmass = 33000\n", "ok.toml").unwrap();
    assert_eq!(
        ok.train.overrides["carbody"]["mass"].as_integer(),
        Some(33000)
    );
    assert_names(
        "[train.overrides.carbody]\nmass = -1.0\n",
        "train.overrides.carbody.mass",
        Some(2),
        "expected a finite number > 0",
    );
    assert_names(
        "[train.overrides]\nwheel_radus = 0.43\n",
        "train.overrides.wheel_radus",
        None,
        "unknown key `wheel_radus`",
    );
    assert_names(
        "[train.overrides.primary]\nkz = \"soft\"\n",
        "train.overrides.primary.kz",
        Some(2),
        "expected a value of type float",
    );
}

#[test]
fn syntax_error_has_line_and_column() {
    let (msg, code) = err("[structure.deck\ne = 1.0\n");
    println!("{msg}");
    assert_eq!(code, 2);
    assert!(msg.contains("line 1, column"), "{msg}");
}

#[test]
fn missing_file_is_an_input_error() {
    let e = Scenario::load("/nonexistent/dir/s.toml").unwrap_err();
    assert_eq!(e.exit_code(), 2);
    assert!(e.to_string().contains("/nonexistent/dir/s.toml"));
}

// `[contact.geometry] mode` used to be parsed and then ignored by the dynamics (which reads
// `[solver] contact_search`): a different value is now refused, the same one accepted.
#[test]
fn geometry_mode_must_repeat_the_solver_contact_search() {
    let (msg, _) = err("[contact.geometry]\nmode = \"online\"\n");
    assert!(
        msg.contains("contact.geometry.mode") && msg.contains("solver.contact_search"),
        "{msg}"
    );
    for ok in [
        "[contact.geometry]\nmode = \"table\"\n",
        "[contact.geometry]\nmode = \"online\"\n[solver]\ncontact_search = \"online\"\n",
    ] {
        Scenario::parse(ok, "ok.toml").unwrap();
    }
}

// `[solver] table_elastic_approach_m`: absent = the static wheel load's Hertz approach, 0 = the
// rigid table, a negative or non-finite approach is refused with the key named.
#[test]
fn table_elastic_approach_must_be_a_non_negative_length() {
    assert_names(
        "[solver]\ntable_elastic_approach_m = -1e-4\n",
        "solver.table_elastic_approach_m",
        None,
        "expected an approach ≥ 0 m",
    );
    for ok in ["", "[solver]\ntable_elastic_approach_m = 0.0\n"] {
        Scenario::parse(ok, "ok.toml").unwrap();
    }
}

// `[solver]` counts: a zero `max_iterations` names its own key (it used to be reported as
// `output_every`), and `max_cutbacks` above its limit (each level doubles a failing step's work)
// is refused; the limit itself is accepted.
#[test]
fn solver_counts_name_their_key_and_cutbacks_are_bounded() {
    assert_names(
        "[solver]\nmax_iterations = 0\n",
        "solver.max_iterations",
        None,
        "expected an integer ≥ 1",
    );
    assert_names(
        "[solver]\noutput_every = 0\n",
        "solver.output_every",
        None,
        "expected an integer ≥ 1",
    );
    assert_names(
        "[solver]\nmax_cutbacks = 21\n",
        "solver.max_cutbacks",
        None,
        "expected at most 20 halvings",
    );
    Scenario::parse("[solver]\nmax_cutbacks = 20\n", "ok.toml").unwrap();
}
