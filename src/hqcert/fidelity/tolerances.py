"""CS-FSTD(H) model-fidelity tolerances: the schema of the requirement file, its loading, and the
options of applying it (:class:`EvaluationContext`)."""

from __future__ import annotations

import functools
import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any, Literal

from numpy.typing import ArrayLike
from pydantic import (
    AfterValidator,
    Field,
    NonNegativeFloat,
    NonNegativeInt,
    PositiveFloat,
    PrivateAttr,
    ValidationInfo,
    field_validator,
    model_validator,
)

from hqcert.errors import InputError
from hqcert.model.files import read_yaml_with_overrides, validate
from hqcert.resources import data_dir
from hqcert.schema import FileSchema
from hqcert.validation import find_by_id

#: The bundled tolerance file in ``requirements/``.
TOLERANCE_FILE = "cs-fstd-h.yaml"
#: Engineering-simulator reference data must match within this fraction of the flight-test
#: tolerance (Part 60 App. C para 11.a).
ENGINEERING_REFERENCE_FRACTION = 0.2
#: Tests that :func:`dynamic_stability` and :func:`transport_delay` read by default.
LONG_TERM_RESPONSE_TEST = "2.c.3.a"
TRANSPORT_DELAY_TEST = "4.a.2"


Status = Literal["sourced", "provisional"]
Level = Literal["B", "C", "D"]
RelBasis = Literal["full_scale", "reference_value", "change_from_trim", "reference_change"]
Response = Literal["oscillatory", "non_oscillatory"]
CheckStatus = Literal["passed", "failed", "not_assessed", "not_applicable"]
Verdict = Literal["passed", "failed", "not_assessed"]
#: Data of one check: ``(t_s, model, reference)``; ``t_s`` None for snapshots and scalars.
Signal = tuple[ArrayLike | None, ArrayLike, ArrayLike | None]

#: Text a report shows next to a result resting on a tolerance of this status.
CAVEATS: dict[str, str] = {
    "provisional": "provisional tolerance: medium-confidence source, verify against CS-FSTD(H)",
}


def _non_blank(text: str) -> str:
    if not text.strip():
        raise ValueError("must not be blank")
    return text


NonBlank = Annotated[str, AfterValidator(_non_blank)]
Quantity = Annotated[str, Field(pattern=r"^[a-z][a-z0-9_]*$")]
Fraction = Annotated[float, Field(gt=0.0, lt=1.0)]


class SiValue(FileSchema):
    """The table's SI equivalent of an absolute tolerance.

    Parameters
    ----------
    value : float
        Tolerance in ``unit``.
    unit : str
        SI unit, e.g. ``"m"``, ``"m/s"``, ``"daN"``.
    """

    value: PositiveFloat
    unit: NonBlank


class Check(FileSchema):
    """One tolerance on one quantity of a test (the fields are described in the file header).

    Parameters
    ----------
    quantity : str
        Compared quantity (helicopter name; see the file's ``evtol_mapping``).
    unit : str, optional
        Unit of ``abs``, of ``full_scale`` and of the data.
    abs : float, optional
        Absolute tolerance in ``unit``.
    rel : float, optional
        Tolerance as a fraction of the ``rel_basis``.
    rel_per_period_index : float, optional
        Control-dynamics period tolerance: the fraction is ``rel_per_period_index · (n + 1)`` for
        period index ``n``.
    rel_basis : {"full_scale", "reference_value", "change_from_trim", "reference_change"}
        Basis of the relative tolerance.
    rel_of : str, optional
        Quantity whose reference value is the basis (the first overshoot for later overshoots).
    full_scale : float, optional
        Full-scale value for ``rel_basis: full_scale`` [unit].
    rule : {"greater_of", "either_may_be_used"}, optional
        ``greater_of``: band = max(abs, rel · |basis|); ``either_may_be_used``: the check is one
        of the alternatives of its ``alternative_group``.
    abs_si : SiValue, optional
        SI equivalent of ``abs``.
    max : dict of level to float, optional
        Upper limit per FFS level [ms] (latency and transport delay).
    window_s : float, optional
        Compared window from the start of the record [s].
    alternative_group : str, optional
        Any passing member passes the group.
    response : {"oscillatory", "non_oscillatory"}, optional
        The response the check applies to; every response when absent.
    applies, also, note, source : str, optional
        The reference's condition and remarks; ``source`` marks a check taken from method text
        rather than from a table row.
    """

    quantity: Quantity
    unit: NonBlank | None = None
    abs: NonNegativeFloat | None = None
    rel: PositiveFloat | None = None
    rel_per_period_index: PositiveFloat | None = None
    rel_basis: RelBasis | None = None
    rel_of: Quantity | None = None
    full_scale: PositiveFloat | None = None
    rule: Literal["greater_of", "either_may_be_used"] | None = None
    abs_si: SiValue | None = None
    max: dict[Level, PositiveFloat] | None = None
    window_s: PositiveFloat | None = None
    alternative_group: Quantity | None = None
    response: Response | None = None
    applies: NonBlank | None = None
    also: NonBlank | None = None
    source: NonBlank | None = None
    note: NonBlank | None = None

    @model_validator(mode="after")
    def _consistent(self) -> Check:
        relative = self.rel is not None or self.rel_per_period_index is not None
        if self.rel is not None and self.rel_per_period_index is not None:
            raise ValueError("give rel or rel_per_period_index, not both")
        if self.max is not None:
            if self.abs is not None or relative:
                raise ValueError("a check with max per level takes no abs or rel")
            if self.unit != "ms":
                raise ValueError("a check with max per level is in unit ms")
        elif self.abs is None and not relative:
            raise ValueError("give abs, rel, rel_per_period_index or max")
        if relative != (self.rel_basis is not None):
            raise ValueError("rel needs rel_basis, and rel_basis needs rel")
        if (self.abs is not None and relative) != (self.rule == "greater_of"):
            raise ValueError("abs and rel together need rule greater_of, and only they")
        if self.rule == "either_may_be_used" and self.alternative_group is None:
            raise ValueError("rule either_may_be_used needs an alternative_group")
        if self.full_scale is not None and self.rel_basis != "full_scale":
            raise ValueError("full_scale needs rel_basis full_scale")
        if self.rel_of is not None and self.rel_basis != "reference_value":
            raise ValueError("rel_of needs rel_basis reference_value")
        if self.abs_si is not None and self.abs is None:
            raise ValueError("abs_si needs abs")
        return self


class FstdTest(FileSchema):
    """One FSTD validation test.

    Parameters
    ----------
    id : str
        Part 60 App. C test id, e.g. ``"2.b.3.a"``.
    name, section, flight_condition : str
        As in the table.
    levels_faa_ffs : tuple of {"B", "C", "D"} or None
        FAA helicopter FFS levels; ``None`` where the marks are not legible.
    levels_note : str, optional
        Remark on the level marks.
    source : str
        Where the numbers were read, naming keys of the file's ``sources``.
    confidence : {"high", "medium", "low"}
        The reference's confidence in the numbers.
    status : {"sourced", "provisional"}
        ``sourced`` for confidence high, ``provisional`` otherwise.
    applicable_evtol : True, False or "partial"
        Whether the test applies to an eVTOL (through the file's ``evtol_mapping``).
    applicable_evtol_note : str, optional
        What applies of a ``partial`` test.
    note : str, optional
        Remark of the reference.
    checks : tuple of Check
        The tolerances; quantities unique within the test.
    """

    id: str = Field(pattern=r"^[0-9]+(\.[0-9a-z]+)+$")
    name: NonBlank
    section: NonBlank
    flight_condition: NonBlank
    levels_faa_ffs: tuple[Level, ...] | None
    levels_note: NonBlank | None = None
    source: NonBlank
    confidence: Literal["high", "medium", "low"]
    status: Status
    applicable_evtol: Literal[True, False, "partial"]
    applicable_evtol_note: NonBlank | None = None
    note: NonBlank | None = None
    checks: tuple[Check, ...] = Field(min_length=1)

    @model_validator(mode="after")
    def _consistent(self) -> FstdTest:
        expected = "sourced" if self.confidence == "high" else "provisional"
        if self.status != expected:
            raise ValueError(
                f"status must be {expected!r} for confidence {self.confidence!r}, "
                f"got {self.status!r}"
            )
        if (self.applicable_evtol == "partial") != (self.applicable_evtol_note is not None):
            raise ValueError("applicable_evtol partial needs applicable_evtol_note, and only it")
        quantities = [c.quantity for c in self.checks]
        repeated = sorted({q for q in quantities if quantities.count(q) > 1})
        if repeated:
            raise ValueError(f"quantities repeat: {repeated}")
        for name, members in self.groups.items():
            if len(members) < 2:
                raise ValueError(f"alternative_group {name!r} has a single member")
        for check in self.checks:
            if check.rel_of is not None and check.rel_of not in quantities:
                raise ValueError(f"{check.quantity}: rel_of {check.rel_of!r} is not a check")
        return self

    @property
    def groups(self) -> dict[str, tuple[Check, ...]]:
        """The alternative groups, by name, members in file order."""
        names = dict.fromkeys(c.alternative_group for c in self.checks if c.alternative_group)
        return {n: tuple(c for c in self.checks if c.alternative_group == n) for n in names}

    def check(self, quantity: str) -> Check:
        """The check on ``quantity``; :class:`InputError` when the test has none."""
        for check in self.checks:
            if check.quantity == quantity:
                return check
        known = ", ".join(c.quantity for c in self.checks)
        raise InputError(f"test {self.id} has no check on {quantity!r}; checks: {known}")

    @property
    def caveat(self) -> str | None:
        """Text that a report must show next to the result; ``None`` for sourced tests."""
        return CAVEATS.get(self.status)


class ControlDynamicsMethod(FileSchema):
    """The control-dynamics (free response) comparison method.

    Parameters
    ----------
    source, procedure : str
        Where the method is printed, and its procedure text.
    significant_overshoot_threshold : float
        An overshoot counts when above this fraction of the initial displacement ``Ad``.
    residual_band_T_Ad : float
        Residual band, a fraction of ``Ad`` about the steady state; zero crossings count only
        once the response has left the band on the other side.
    overshoot_count_tolerance : int
        Allowed difference of the numbers of significant overshoots.
    T_P0, T_P1, T_P2 : float
        Tolerances of the time to the first zero crossing and of the first two full-cycle
        periods, fractions of the reference value.
    T_Pn_per_index : float
        ``T_Pn = T_Pn_per_index · (n + 1)``; must agree with ``T_P0`` to ``T_P2``.
    T_A1, T_An : float
        Tolerances of the first and of later overshoots, fractions of the reference ``A1``.
    amplitude_note, note : str
        What the amplitude tolerances rest on; what the fractions are fractions of.
    overdamped_time_to_90pct_tolerance : float
        Tolerance of the time to 90 % of the change of an overdamped response, a fraction of the
        reference value.
    """

    source: NonBlank
    procedure: NonBlank
    significant_overshoot_threshold: Fraction
    residual_band_T_Ad: Fraction
    overshoot_count_tolerance: NonNegativeInt
    T_P0: PositiveFloat
    T_P1: PositiveFloat
    T_P2: PositiveFloat
    T_Pn_per_index: PositiveFloat
    T_A1: PositiveFloat
    T_An: PositiveFloat
    amplitude_note: NonBlank
    overdamped_time_to_90pct_tolerance: PositiveFloat
    note: NonBlank

    @model_validator(mode="after")
    def _periods_agree(self) -> ControlDynamicsMethod:
        for n, value in enumerate((self.T_P0, self.T_P1, self.T_P2)):
            expected = self.T_Pn_per_index * (n + 1)
            if not math.isclose(value, expected, rel_tol=1e-9):
                raise ValueError(
                    f"T_P{n} = {value:g} disagrees with T_Pn_per_index * {n + 1} = {expected:g}"
                )
        return self

    def period_tolerance(self, n: int) -> float:
        """Tolerance of period ``n`` (0: time to the first zero crossing), a fraction."""
        return (self.T_P0, self.T_P1, self.T_P2)[n] if n <= 2 else self.T_Pn_per_index * (n + 1)

    def overshoot_tolerance(self, n: int) -> float:
        """Tolerance of overshoot ``n`` (1: the first), a fraction of the reference ``A1``."""
        return self.T_A1 if n == 1 else self.T_An


class EvtolQuantity(FileSchema):
    """The eVTOL quantity compared in place of a helicopter quantity.

    Parameters
    ----------
    evtol_quantity : str
        Default eVTOL data name.
    unit : str
        Unit of the eVTOL data in the percentage checks.
    alternatives : tuple of str
        Further data names accepted, in order.
    note : str
        What the quantity is and why it maps.
    """

    evtol_quantity: Quantity
    unit: NonBlank
    alternatives: tuple[Quantity, ...] = ()
    note: NonBlank


class RelBasisText(FileSchema):
    """Meaning of each ``rel_basis`` (text of the reference)."""

    full_scale: NonBlank
    reference_value: NonBlank
    change_from_trim: NonBlank
    reference_change: NonBlank


class ToleranceSemantics(FileSchema):
    """The rules that apply the tolerances (text of the reference, and how hqcert applies them)."""

    greater_of: NonBlank
    either_may_be_used: NonBlank
    rel_basis: RelBasisText
    time_histories: NonBlank
    non_flight_test_reference: NonBlank
    low_speed_airspeed: NonBlank
    application: NonBlank


@dataclass(frozen=True)
class EvaluationContext:
    """What the evaluation of a test needs besides the data.

    Parameters
    ----------
    level : {"B", "C", "D"}, optional
        FFS level, for the checks with a per-level maximum.
    response : {"oscillatory", "non_oscillatory"}, optional
        Character of the response; checks for the other character are not applicable. Every
        check applies when ``None``.
    engineering_reference : bool
        Reference data from an engineering simulator (bands times 0.2).
    si_units : bool
        Data in the SI units of the checks' ``abs_si``.
    full_scale : dict of str to float
        Full normal operating range from neutral by quantity, in the check's unit; overrides the
        check's ``full_scale``.
    trim_value : dict of str to float
        Trim value by quantity (``change_from_trim`` checks).
    reference_change : dict of str to float
        Total reference change by quantity (``reference_change`` checks); by default the range
        of the reference over the window (time histories) or the reference itself (snapshots).
    reference_value : dict of str to float
        A scalar basis by quantity for ``reference_value`` checks (e.g. the peak rate); by
        default the reference at each sample.
    aliases : dict of str to tuple of str
        Further data names of a quantity, in order (the eVTOL mapping; see
        :meth:`ToleranceLibrary.context`).
    """

    level: str | None = None
    response: Response | None = None
    engineering_reference: bool = False
    si_units: bool = False
    full_scale: Mapping[str, float] = field(default_factory=dict)
    trim_value: Mapping[str, float] = field(default_factory=dict)
    reference_change: Mapping[str, float] = field(default_factory=dict)
    reference_value: Mapping[str, float] = field(default_factory=dict)
    aliases: Mapping[str, tuple[str, ...]] = field(default_factory=dict)


class ToleranceLibrary(FileSchema):
    """The FSTD validation tests of a tolerance file.

    Parameters
    ----------
    schema_version : 1
        File format version.
    document, title, reference : str
        The standard, the table's title, the project reference the numbers come from.
    notes : tuple of str
        Remarks on the whole table.
    sources : dict of str to str
        Source keys cited by the tests.
    tolerance_semantics : ToleranceSemantics
        The rules.
    control_dynamics : ControlDynamicsMethod
        The free-response method.
    evtol_mapping : dict of str to EvtolQuantity
        eVTOL data names for helicopter quantities.
    tests : tuple of FstdTest
        The tests; ids unique.
    """

    schema_version: Literal[1]
    document: NonBlank
    title: NonBlank
    reference: NonBlank
    notes: tuple[NonBlank, ...] = ()
    sources: dict[str, NonBlank] = Field(min_length=1)
    tolerance_semantics: ToleranceSemantics
    control_dynamics: ControlDynamicsMethod
    evtol_mapping: dict[Quantity, EvtolQuantity] = {}
    tests: tuple[FstdTest, ...] = Field(min_length=1)
    _file: Path | None = PrivateAttr(default=None)
    _files: tuple[Path, ...] = PrivateAttr(default=())

    @field_validator("tests")
    @classmethod
    def _unique_and_cited(cls, tests: tuple[FstdTest, ...], info: ValidationInfo):
        sources = info.data.get("sources", {})
        seen: set[str] = set()
        for index, test in enumerate(tests):
            if test.id in seen:
                raise ValueError(f"test {index}: id {test.id!r} repeats")
            seen.add(test.id)
            for part in test.source.split(";"):
                if sources and not any(key in part for key in sources):
                    raise ValueError(
                        f"test {index} ({test.id}): source {part.strip()!r} names none of the "
                        f"sources {sorted(sources)}"
                    )
        return tests

    @model_validator(mode="after")
    def _mapping_of_known_quantities(self) -> ToleranceLibrary:
        quantities = {c.quantity for t in self.tests for c in t.checks}
        unknown = sorted(set(self.evtol_mapping) - quantities)
        if unknown:
            raise ValueError(f"evtol_mapping names quantities that no check compares: {unknown}")
        return self

    @property
    def file(self) -> Path | None:
        """The file read by :func:`load_tolerances`; ``None`` when built in code."""
        return self._file

    @property
    def files(self) -> tuple[Path, ...]:
        """Every file read by :func:`load_tolerances` (bundled first); empty when built in code."""
        return self._files

    @property
    def ids(self) -> tuple[str, ...]:
        """Test ids in file order."""
        return tuple(t.id for t in self.tests)

    def get(self, test_id: str) -> FstdTest:
        """The test with id ``test_id``.

        Raises
        ------
        InputError
            When the id is unknown, listing close ids.
        """
        return find_by_id(self.tests, test_id, "FSTD test")

    @property
    def aliases(self) -> dict[str, tuple[str, ...]]:
        """Data names accepted for each mapped helicopter quantity, eVTOL default first."""
        return {q: (m.evtol_quantity, *m.alternatives) for q, m in self.evtol_mapping.items()}

    def context(self, **options: Any) -> EvaluationContext:
        """An :class:`EvaluationContext` that reads eVTOL data names (``options`` as its fields)."""
        return EvaluationContext(aliases=self.aliases, **options)


def load_tolerances(
    path: str | os.PathLike | None = None, *, overrides: Sequence[str | os.PathLike] = ()
) -> ToleranceLibrary:
    """Read and validate a tolerance file, then the user's tolerance files.

    Parameters
    ----------
    path : path-like, optional
        The file; by default the bundled ``requirements/cs-fstd-h.yaml``.
    overrides : sequence of path-like
        Files read after it, in order (a plan's ``tolerances:``), each with ``tests`` (and
        optionally ``sources``): a test with a known id replaces it, a new id is added.

    Returns
    -------
    ToleranceLibrary
        The validated tests, with ``file`` the file read first and ``files`` every file read.

    Raises
    ------
    InputError
        When a file is missing or malformed, naming the file and the field.
    """
    file = data_dir("requirements") / TOLERANCE_FILE if path is None else Path(path)
    extra = [Path(p) for p in overrides]
    data, named = read_yaml_with_overrides(file, extra, "tests", merged=("sources",))
    library = validate(ToleranceLibrary, data, file=named)
    library._file = file
    library._files = (file, *extra)
    return library


@functools.cache
def bundled_tolerances() -> ToleranceLibrary:
    """The bundled tolerance file, read once."""
    return load_tolerances()
