"""Similarity rules: a sub-scale vehicle's metrics carried to the full-scale aircraft it stands for.

Criteria written for full-size aircraft judge a sub-scale demonstrator only through a stated
similarity rule. Under Froude similarity with length scale ``N = L_full / L_model`` a quantity of
dimensions length^a time^b scales from model to full scale by ``N^(a + b/2)``: times × √N,
frequencies and rates ÷ √N, speeds × √N, attitudes and ratios unchanged. The rule (the power of
``N`` per dimension), the dimensions of every metric quantity and what the rule leaves unscaled are
data, in ``requirements/similarity.yaml``; :func:`load_similarity` reads them.

Without a rule the vehicle is judged as if full size (:data:`AS_FULL_SIZE`): nothing is scaled.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, FiniteFloat

from hqcert.errors import InputError
from hqcert.model.files import read_yaml, validate
from hqcert.resources import data_dir
from hqcert.schema import FileSchema

Dimension = Literal["length", "time"]


class _Rule(FileSchema):
    title: str
    source: str
    status: Literal["sourced", "provisional", "illustrative"]
    exponents: dict[Dimension, FiniteFloat]
    unscaled: tuple[str, ...] = ()


class _SimilarityFile(FileSchema):
    schema_version: Literal[1]
    rules: dict[str, _Rule] = Field(min_length=1)
    quantities: dict[str, dict[Dimension, FiniteFloat]]


class SimilaritySpec(FileSchema):
    """The plan's ``similarity`` section.

    Parameters
    ----------
    rule : {"froude"}
        The similarity rule.
    length_scale : float
        ``N = L_full / L_model`` (> 0), an applicant assumption.
    basis : str
        How ``N`` was chosen (e.g. the ratio of wing spans to a named aircraft class).
    """

    rule: Literal["froude"]
    length_scale: Annotated[float, Field(gt=0.0, allow_inf_nan=False)]
    basis: Annotated[str, Field(min_length=1, pattern=r"\S")]


@dataclass(frozen=True)
class Similarity:
    """A similarity rule applied with one length scale.

    Parameters
    ----------
    rule : str or None
        Rule name (``"froude"``); ``None`` for none (judged as if full size).
    title : str
        The rule's name in words.
    length_scale : float
        ``N = L_full / L_model`` (1 without a rule).
    basis : str or None
        How ``N`` was chosen.
    powers : dict of str to float
        Per quantity, the power of ``N`` that takes it from model to full scale.
    unscaled : tuple of str
        What the rule leaves unscaled, in words.
    source : str
        Where the rule comes from.
    """

    rule: str | None
    title: str
    length_scale: float = 1.0
    basis: str | None = None
    powers: Mapping[str, float] = field(default_factory=dict)
    unscaled: tuple[str, ...] = ()
    source: str = ""

    def factor(self, quantity: str) -> float:
        """Model-to-full-scale factor of ``quantity`` (1 without a rule).

        Raises
        ------
        InputError
            When a rule applies and the quantity's dimensions are not listed.
        """
        if self.rule is None:
            return 1.0
        if quantity not in self.powers:
            raise InputError(
                f"{self.title} cannot scale {quantity!r}: its dimensions are not listed",
                file=similarity_file(),
                field="quantities",
            )
        return self.length_scale ** self.powers[quantity]

    def full_scale(self, values: Mapping[str, object]) -> dict:
        """``values`` (floats, ``None`` or arrays by quantity) at full scale.

        ``None`` stays ``None``; NaN and infinities stay what they are.
        """
        out = {}
        for quantity, value in values.items():
            factor = self.factor(quantity)
            if value is None or factor == 1.0:
                out[quantity] = value
            elif isinstance(value, np.ndarray):
                out[quantity] = value * factor
            else:
                out[quantity] = float(value) * factor
        return out

    def scaled(self, quantities) -> dict[str, float]:
        """The factors of the quantities that the rule changes (empty when none does)."""
        return {q: f for q in quantities if (f := self.factor(q)) != 1.0}

    def note(self, quantities) -> str | None:
        """What a check that reads ``quantities`` states, or None when none of them scales."""
        factors = self.scaled(quantities)
        if not factors:
            return None
        parts = ", ".join(
            f"{q} × {_number(f)}" if f > 1 else f"{q} ÷ {_number(1 / f)}"
            for q, f in factors.items()
        )
        return f"judged at full scale, {self.title} with N = {_number(self.length_scale)}: {parts}"

    @property
    def statement(self) -> str:
        """One sentence for the report's top and the verdict."""
        if self.rule is None:
            return (
                "No similarity rule: the vehicle was judged as if full size against criteria "
                "written for full-size aircraft."
            )
        root = _number(math.sqrt(self.length_scale))
        return (
            f"Judged at full scale under {self.title}, length scale N = "
            f"{_number(self.length_scale)} (an applicant assumption: {self.basis}): times × √N = "
            f"{root}, frequencies and rates ÷ {root}, attitudes unchanged."
        )

    def to_dict(self) -> dict:
        """The ``similarity`` block of ``results.json``."""
        return {
            "rule": self.rule,
            "title": self.title,
            "length_scale": self.length_scale,
            "basis": self.basis,
            "statement": self.statement,
            "factors": {q: self.factor(q) for q in self.powers} if self.rule else {},
            "unscaled": list(self.unscaled),
            "source": self.source,
        }


AS_FULL_SIZE = Similarity(rule=None, title="no similarity rule")


def _number(value: float) -> str:
    return f"{value:.6g}"


def similarity_file():
    """The bundled similarity rules, ``requirements/similarity.yaml``."""
    return data_dir("requirements") / "similarity.yaml"


@functools.cache
def _rules() -> _SimilarityFile:
    path = similarity_file()
    return validate(_SimilarityFile, read_yaml(path), file=path)


def load_similarity(spec: SimilaritySpec | None) -> Similarity:
    """The similarity of a plan's ``similarity`` section (:data:`AS_FULL_SIZE` for ``None``).

    Parameters
    ----------
    spec : SimilaritySpec or None

    Returns
    -------
    Similarity
        With the power of ``N`` of every listed quantity: the sum over its dimensions of the
        dimension's exponent times the rule's exponent of that dimension.
    """
    if spec is None:
        return AS_FULL_SIZE
    data = _rules()
    rule = data.rules[spec.rule]
    powers = {
        quantity: sum(power * rule.exponents.get(d, 0.0) for d, power in dimensions.items())
        for quantity, dimensions in data.quantities.items()
    }
    return Similarity(
        rule=spec.rule,
        title=rule.title,
        length_scale=spec.length_scale,
        basis=spec.basis,
        powers=powers,
        unscaled=rule.unscaled,
        source=" ".join(rule.source.split()),
    )
