"""The public API: verbs over data, python-control both ways, result objects."""

import dataclasses
import inspect
import itertools
import re
from pathlib import Path

import control
import matplotlib
import numpy as np
import pytest
import yaml

import hqcert
from hqcert.errors import InputError
from hqcert.metrics.identification import identify

matplotlib.use("Agg")

ROOT = Path(__file__).resolve().parent.parent
MODEL = ROOT / "models" / "polimi-evtol"


# ----------------------------------------------------------------------------- the report's numbers
def test_public_script_reproduces_the_assessment(tmp_path, reference_aircraft, hover, forward_6ms):
    """Trim, linearise and bandwidth through the public API give the assessment's ω_BW and τp
    (the bundled plan's numerical settings) to 1e-9."""
    checks = [
        {
            "id": f"{axis}-{name}",
            "metric": "bandwidth",
            "condition": name,
            "axis": axis,
            "criterion": f"ads33e.bandwidth.{axis}.hover.other_mte",
        }
        for name in ("hover", "6 m/s")
        for axis in ("pitch", "roll")
    ]
    plan = {
        "name": "bandwidths",
        "model": str(MODEL),
        "conditions": [{"name": "hover", "speed_m_s": 0.0}, {"name": "6 m/s", "speed_m_s": 6.0}],
        "checks": checks,
        "settings": {"n_grid": 500},
    }
    (tmp_path / "plan.yaml").write_text(yaml.safe_dump(plan))
    results = hqcert.assess(tmp_path / "plan.yaml")
    by_id = {c.id: c.values for c in results.checks}

    aircraft = hqcert.load_model(MODEL)
    for name, speed in (("hover", 0.0), ("6 m/s", 6.0)):
        model = hqcert.linearize(aircraft, hqcert.trim(aircraft, speed_m_s=speed))
        for axis in ("pitch", "roll"):
            result = hqcert.bandwidth(model, axis=axis)
            assert result.response_type == "acah"  # from the control law, not a default
            report = by_id[f"{axis}-{name}"]
            assert result.omega_bw_rad_s == pytest.approx(report["omega_bw_rad_s"], rel=1e-9)
            assert result.tau_p_s == pytest.approx(report["tau_p_s"], rel=1e-9)


@pytest.mark.parametrize("axis", ["pitch", "roll"])
def test_statespace_with_pade_delays_converges_to_the_exact_delays(hover, axis):
    _, model = hover
    exact = hqcert.bandwidth(model, axis=axis)
    errors = []
    for order in (1, 2, 3):  # higher orders of millisecond delays are ill-conditioned
        system = model.to_statespace(pade_order=order)
        assert isinstance(system, control.StateSpace)
        pade = hqcert.bandwidth(system, axis=axis, response_type="acah")
        errors.append(
            max(
                abs(pade.omega_bw_rad_s - exact.omega_bw_rad_s) / exact.omega_bw_rad_s,
                abs(pade.tau_p_s - exact.tau_p_s) / exact.tau_p_s,
            )
        )
    assert errors[0] > 1e-6  # the first-order approximant is visibly off
    assert all(b < a for a, b in itertools.pairwise(errors))
    assert errors[-1] < 1e-9  # the third order, the plans' default


def test_response_type_is_never_guessed(hover):
    _, model = hover
    with pytest.raises(InputError, match="response_type"):
        hqcert.bandwidth(model.to_statespace(), axis="pitch")
    with pytest.raises(InputError, match="response_type"):
        hqcert.bandwidth(control.tf([1.0], [1.0, 0.0]))
    bare = hqcert.LinearModel.from_statespace(model.to_statespace())
    with pytest.raises(InputError, match="response_type"):
        hqcert.bandwidth(bare, axis="pitch")


def test_response_types_survive_a_yaml_file(tmp_path, hover):
    _, model = hover
    loaded = hqcert.load_linear(hqcert.save_linear(model, tmp_path / "hover.yaml"))
    assert loaded.response_types == {"pitch": "acah", "roll": "acah", "yaw": "rate"}
    assert hqcert.bandwidth(loaded, axis="yaw").response_type == "rate"


# ----------------------------------------------------------------------------- python-control
def test_from_statespace_keeps_input_delays_exact():
    system = control.ss(
        [[-2.0, 0.0], [1.0, 0.0]], [[1.0], [0.0]], [[0.0, 1.0]], [[0.0]],
        inputs=["d_lon"], outputs=["theta"], states=["q", "theta"],
    )  # fmt: skip
    model = hqcert.LinearModel.from_statespace(system, delays={"d_lon": 0.1}, name="m")
    omega = np.array([0.3, 2.0, 9.0])
    expected = 1.0 / (1j * omega * (1j * omega + 2.0)) * np.exp(-0.1j * omega)
    np.testing.assert_allclose(model.frequency_response(omega)[:, 0, 0], expected, rtol=1e-12)
    assert model.state_names == ["q", "theta"] and model.inputs[0].delay_s == 0.1
    # to_statespace carries the input delay as a Padé approximant
    pade = model.to_statespace(pade_order=6)
    np.testing.assert_allclose(pade(1j * omega), expected, rtol=1e-6)
    with pytest.raises(InputError, match="unknown inputs"):
        hqcert.LinearModel.from_statespace(system, delays={"d_lat": 0.1})
    with pytest.raises(InputError, match="continuous time"):
        hqcert.LinearModel.from_statespace(control.c2d(system, 0.01))


def test_bandwidth_of_mimo_statespace_selects_the_channel():
    """exp(-τs)/s (rate response): ω_BW = π/(4τ), ω180 = π/(2τ), τp = τ/2 (closed form)."""
    tau = 0.1
    num, den = control.pade(tau, 8)
    delayed_integrator = control.tf(num, np.polymul(den, [1.0, 0.0]))
    first_order = control.ss(control.tf([5.0], [1.0, 5.0]))
    blocks = control.append(first_order, control.ss(delayed_integrator))
    mimo = control.ss(
        blocks.A, blocks.B, blocks.C, blocks.D, inputs=["d_lat", "d_lon"], outputs=["phi", "q"]
    )
    by_name = hqcert.bandwidth(mimo, output="q", input="d_lon", response_type="rate")
    by_index = hqcert.bandwidth(mimo, output=1, input=1, response_type="rate")
    assert by_name.omega_bw_rad_s == pytest.approx(np.pi / (4 * tau), rel=1e-6)
    assert by_name.omega_180_rad_s == pytest.approx(np.pi / (2 * tau), rel=1e-6)
    assert by_name.tau_p_s == pytest.approx(tau / 2, rel=1e-5)
    assert by_index.omega_bw_rad_s == by_name.omega_bw_rad_s
    with pytest.raises(InputError, match="2 outputs"):
        hqcert.bandwidth(mimo, response_type="rate")
    with pytest.raises(InputError, match="unknown output 'r'"):
        hqcert.bandwidth(mimo, output="r", input="d_lon", response_type="rate")


def test_bandwidth_of_frequency_response_data_and_identified_responses(hover):
    _, model = hover
    exact = hqcert.bandwidth(model, axis="pitch")
    omega = np.geomspace(0.05, 150.0, 600)
    data = control.frd(
        model.frequency_response(omega).transpose(1, 2, 0),
        omega,
        inputs=model.input_names,
        outputs=model.output_names,
    )
    from_data = hqcert.bandwidth(data, axis="pitch", response_type="acah")
    assert from_data.omega_bw_rad_s == pytest.approx(exact.omega_bw_rad_s, rel=1e-4)
    assert from_data.tau_p_s == pytest.approx(exact.tau_p_s, rel=1e-3)
    with pytest.raises(InputError, match="within the data"):
        hqcert.bandwidth(data, axis="pitch", response_type="acah", band_rad_s=(0.01, 100.0))

    # an identified response -> python-control FRD holding the same numbers
    dt = 0.01
    t = np.arange(0.0, 60.0, dt)
    u = np.random.default_rng(0).standard_normal(t.size)
    y = np.convolve(u, np.exp(-2.0 * t) * dt)[: t.size]  # 1/(s + 2)
    found = identify(t, u, y, omega_min_rad_s=0.5, omega_max_rad_s=20.0)
    frd = found.to_frd()
    np.testing.assert_array_equal(frd.omega, found.omega_rad_s)
    np.testing.assert_array_equal(np.asarray(frd.frdata)[0, 0], found.response)
    frame = found.to_frame()
    np.testing.assert_array_equal(frame["coherence"], found.coherence)


# ----------------------------------------------------------------------------- result objects
def test_modes_frame_and_plot_hold_the_eigenvalues():
    system = control.ss([[-1.0, 2.0], [-2.0, -1.0]], [[1.0], [0.0]], [[1.0, 0.0]], [[0.0]])
    found = hqcert.modes(system)
    frame = found.to_frame()
    assert len(found) == 2
    np.testing.assert_allclose(frame["real"], [-1.0, -1.0], rtol=1e-12)
    np.testing.assert_allclose(sorted(frame["imag"]), [-2.0, 2.0], rtol=1e-12)
    np.testing.assert_allclose(frame["zeta"], 1 / np.sqrt(5.0))
    assert found.to_dict()["modes"][0]["omega_n_rad_s"] == pytest.approx(np.sqrt(5.0))
    ax = found.plot()
    xs, ys = ax.lines[0].get_data()
    np.testing.assert_array_equal(xs, frame["real"])
    np.testing.assert_array_equal(ys, frame["imag"])


def test_bandwidth_result_frame_and_plot(hover):
    _, model = hover
    result = hqcert.bandwidth(model, axis="roll")
    frame = result.to_frame()
    np.testing.assert_array_equal(frame["phase_deg"], result.phase_deg)
    _, phase_ax = result.plot()
    np.testing.assert_array_equal(phase_ax.lines[0].get_xdata(), result.omega_rad_s)
    marked = [line.get_xdata()[0] for line in phase_ax.lines[1:4]]
    assert result.omega_bw_phase_rad_s in marked and result.omega_180_rad_s in marked
    with pytest.raises(dataclasses.FrozenInstanceError):
        result.tau_p_s = 0.0


@pytest.mark.slow
def test_quickness_through_the_api(reference_aircraft, hover):
    point, _ = hover
    study = hqcert.quickness(reference_aircraft, point, "pitch", [5.0, 10.0])
    frame = study.to_frame()
    assert list(frame["target_deg"]) == [5.0, 10.0]
    assert list(frame["q_per_s"]) == [p.q_per_s for p in study.points]
    _, ys = study.plot().lines[0].get_data()
    assert list(ys) == [p.q_per_s for p in study.points]


def test_trim_frame_holds_the_rotor_speeds(hover):
    point, _ = hover
    frame = point.to_frame()
    lift = frame[frame["kind"] == "lift"]
    np.testing.assert_array_equal(lift["omega_rad_s"], point.rotor_omega_rad_s)
    np.testing.assert_allclose(lift["rpm"], point.rotor_omega_rad_s * 60 / (2 * np.pi))
    assert list(lift["name"]) == list(point.rotor_names)


def test_trim_takes_a_condition_or_its_fields_not_both(reference_aircraft):
    with pytest.raises(InputError, match="not both"):
        hqcert.trim(reference_aircraft, hqcert.TrimCondition(), speed_m_s=6.0)
    with pytest.raises(InputError, match="kind"):
        hqcert.linearize(reference_aircraft, None, kind="open_loop")


def test_assess_takes_objects_as_well_as_paths(tmp_path, reference_aircraft):
    plan_file = tmp_path / "plan.yaml"
    plan_file.write_text(
        yaml.safe_dump(
            {
                "name": "one",
                "model": str(MODEL),
                "conditions": [{"name": "hover"}],
                "checks": [
                    {
                        "id": "pitch-bw",
                        "metric": "bandwidth",
                        "condition": "hover",
                        "axis": "pitch",
                        "criterion": "ads33e.bandwidth.pitch.hover.other_mte",
                    }
                ],
            }
        )
    )
    by_path = hqcert.assess(plan_file)
    plan = hqcert.load_plan(plan_file)
    assert plan.file == plan_file
    by_objects = hqcert.assess(plan, aircraft=reference_aircraft, criteria=hqcert.load_criteria())
    assert by_objects.checks[0].values == by_path.checks[0].values
    row = by_objects.to_frame().iloc[0]
    assert row["id"] == "pitch-bw" and row["level"] == by_objects.checks[0].level
    assert row["omega_bw_rad_s"] == by_objects.checks[0].values["omega_bw_rad_s"]
    in_memory = plan.model_copy()
    in_memory._file = None
    results = hqcert.assess(in_memory, aircraft=reference_aircraft)
    assert results.checks[0].values == by_path.checks[0].values
    (plan_input,) = [i for i in results.provenance["inputs"] if i["role"] == "plan"]
    assert plan_input["path"] == "one (in memory)" and len(plan_input["sha256"]) == 64


# ----------------------------------------------------------------------------- the surface
_UNIT_SUFFIX = re.compile(r"_(s|deg|rad|rad_s|m|m_s|pct|n|nm|kg|hz|deg_s|per_s)$")


def _public():
    """Public names and what documents them (the callable package ``hqcert.assess`` runs
    ``hqcert.api.assess``)."""
    import hqcert.api

    return [
        (name, hqcert.api.assess if name == "assess" else getattr(hqcert, name))
        for name in hqcert.__all__
        if name != "__version__"
    ]


def test_assess_is_the_verb_and_the_package():
    import hqcert.assess.run  # binds the package as hqcert.assess

    assert callable(hqcert.assess) and hqcert.assess.run.run_assessment
    assert "hqcert.api.assess" in hqcert.assess.__doc__


def test_the_surface_is_what_the_documentation_lists():
    expected = {
        *("load_model", "load_linear", "save_linear", "trim", "linearize", "bandwidth", "modes"),
        *("quickness", "identify", "load_plan", "assess", "load_criteria"),
    }
    assert expected <= set(hqcert.__all__)
    for name in hqcert.__all__:
        assert name in hqcert.__doc__ or name == "__version__", name


@pytest.mark.parametrize("name, obj", _public(), ids=[n for n, _ in _public()])
def test_every_public_name_has_a_numpydoc_docstring_with_units(name, obj):
    doc = inspect.getdoc(obj)
    assert doc and len(doc.splitlines()[0]) > 10, f"{name}: no summary line"
    if inspect.isclass(obj) and issubclass(obj, Exception):
        return
    section = "Parameters"
    assert re.search(rf"^{section}\n-+$", doc, re.M), f"{name}: no {section} section"
    target = obj
    parameters = [
        p
        for p in inspect.signature(target).parameters.values()
        if p.name not in ("self", "cls") and p.kind not in (p.VAR_KEYWORD, p.VAR_POSITIONAL)
    ]
    body = doc.split(section, 1)[1]
    for parameter in parameters:
        entry = re.search(rf"^([\w, ]*\b{parameter.name}\b[\w, ]*) :(.*(?:\n    .*)*)", body, re.M)
        assert entry, f"{name}: parameter {parameter.name} undocumented"
        if _UNIT_SUFFIX.search(parameter.name):
            assert re.search(r"\[[^\]]+\]", entry.group(2)), (
                f"{name}: {parameter.name} has no [unit] in its description"
            )
    if not inspect.isclass(obj):
        assert re.search(r"^Returns\n-+$", doc, re.M), f"{name}: no Returns section"


def test_cli_bandwidth_of_an_aircraft_uses_its_control_law(capsys, hover):
    from hqcert.cli.main import main

    assert main(["bandwidth", str(MODEL), "--input", "d_lon", "--output", "theta", "--json"]) == 0
    printed = __import__("json").loads(capsys.readouterr().out)
    expected = hqcert.bandwidth(hover[1], axis="pitch")
    assert printed["response_type"] == "acah"
    assert printed["omega_bw_rad_s"] == pytest.approx(expected.omega_bw_rad_s, rel=1e-12)
