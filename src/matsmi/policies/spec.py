"""What a ``--policy`` string names, decided once and without torch.

:func:`policy_spec` turns the string into a :class:`PolicySpec`: a planner of the registry,
``oracle`` or ``informed`` (privileged), a shipped pretrained policy, ``all`` (the set ``matsmi evaluate``
flies, :func:`expand_policies`), a trained run directory or a plan file. Only the names live
here: building the policy is the job of its own module (the planners' registry,
:mod:`matsmi.policies.plans`, :mod:`matsmi.rl.policy` for learned actors, which needs torch),
so checking ``--policy spiral`` never imports the learners.

Reserved names always win over files: with a directory ``./spiral`` present, ``spiral`` is
still the planner; write ``./spiral`` to mean the directory.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from matsmi.config import ScenarioConfig, package_dir, speed_text
from matsmi.errors import ConfigError
from matsmi.policies.registry import planner_names
from matsmi.sim.current_error import measures_currents

ORACLE = "oracle"
INFORMED = "informed"
"""The measured-currents world's value-of-information bound (privileged): ``replan`` moving its
particles with the true current (:mod:`matsmi.policies.planners.current_replan`). A reserved
name like ``oracle``, not a planner of the registry, because it is built from the world (it
reads the episode's drift): the registry's builders get only the scenario, so no honest
planner can reach the world."""
ALL = "all"
PRETRAINED = ("matsmi-pretrained", "maddpg-pretrained", "mappo-pretrained")
"""The shipped policies: ``matsmi/pretrained/{algo}-{speed}mps.pt``, trained in the paper's world,
and ``{algo}-{scenario}-{speed}mps.pt``, trained in another preset's (:func:`pretrained_path`)."""

KINDS = ("planner", "oracle", "informed", "pretrained", "all", "run", "plan")
LEARNED = ("pretrained", "run")


@dataclass(frozen=True)
class PolicySpec:
    """A parsed ``--policy``: its ``kind`` (one of :data:`KINDS`), the ``name`` as given, and
    for a run directory or a plan file its ``path``."""

    kind: str
    name: str
    path: Path | None = None

    @property
    def learned(self) -> bool:
        """A trained run directory or a shipped pretrained policy: actors that need torch."""
        return self.kind in LEARNED


def policy_spec(text: str | PolicySpec) -> PolicySpec:
    """What ``text`` names (a :class:`PolicySpec` is returned as it is). A string that names
    none of the kinds is refused with every accepted name, or with "does not exist" when it
    is a path."""
    if isinstance(text, PolicySpec):
        return text
    if text == ORACLE:
        return PolicySpec("oracle", text)
    if text == INFORMED:
        return PolicySpec("informed", text)
    if text in planner_names():
        return PolicySpec("planner", text)
    if text in PRETRAINED:
        return PolicySpec("pretrained", text)
    if text == ALL:
        return PolicySpec("all", text)
    path = Path(text)
    if path.is_dir():
        return PolicySpec("run", text, path)
    if path.suffix == ".json" and path.is_file():
        return PolicySpec("plan", text, path)
    if path.exists():
        raise ConfigError(f"policy {text!r} is a file, not a run directory; accepted: {accepted()}")
    if len(path.parts) > 1 or text.startswith(".") or path.suffix:
        raise ConfigError(f"policy path {text!r} does not exist; accepted: {accepted()}")
    raise ConfigError(f"unknown policy {text!r}; accepted: {accepted()}")


def accepted() -> str:
    """Every kind of ``--policy``, for a message refusing one."""
    return (
        f"planners {', '.join(planner_names())}; {ORACLE} (privileged); {INFORMED} "
        "(privileged, the measured-currents world); "
        f"{', '.join(PRETRAINED)}; {ALL}; the path of a trained run directory; or a plan file "
        "(.json, written by `matsmi plan`)"
    )


def single(spec: PolicySpec) -> PolicySpec:
    """``spec``, refused when it is ``all``: where one policy is flown."""
    if spec.kind == "all":
        raise ConfigError(
            f"policy {ALL!r} names several policies; only `matsmi evaluate` flies them all: "
            "give one of the planners, the oracle, a pretrained policy, a run directory or a "
            "plan file"
        )
    return spec


def expand_policies(text: str | PolicySpec, config: ScenarioConfig) -> list[PolicySpec]:
    """``all``: the shipped pretrained policies for this speed, every planner that differs in
    this scenario, the oracle (and ``informed`` in the measured-currents world); any other spec
    alone."""
    spec = policy_spec(text)
    if spec.kind != "all":
        return [spec]
    names = [*shipped_for(config), *planner_names(config), ORACLE]
    if measures_currents(config):
        names.append(INFORMED)
    return [policy_spec(name) for name in names]


def _shipped_file(name: str, config: ScenarioConfig) -> Path:
    """The file of the policy ``name`` for ``config``'s target speed: the one trained in
    ``config``'s world (its preset name) where one is shipped, since such a policy observes
    what its world offers (a beacon's bearings, the belief weighed by the pings); the paper
    world's otherwise (its observation is every world's, :func:`matsmi.rl.policy.policy_scenario`)."""
    folder = package_dir() / "pretrained"
    algo, speed = name.removesuffix("-pretrained"), speed_text(config.drift.target_speed)
    own = folder / f"{algo}-{config.name}-{speed}mps.pt"
    return own if own.is_file() else folder / f"{algo}-{speed}mps.pt"


def shipped_for(config: ScenarioConfig) -> list[str]:
    """The pretrained policy names shipped for ``config``'s target speed."""
    return [name for name in PRETRAINED if _shipped_file(name, config).is_file()]


def pretrained_path(name: str, config: ScenarioConfig) -> Path:
    """The shipped policy file for ``name`` in ``config``'s world at its target speed."""
    algo = name.removesuffix("-pretrained")
    path = _shipped_file(name, config)
    if not path.is_file():
        available = sorted(p.stem for p in path.parent.glob(f"{algo}-*mps.pt"))
        raise ConfigError(
            f"no pretrained {algo} policy for target speed "
            f"{speed_text(config.drift.target_speed)} m/s; shipped: {', '.join(available) or 'none'}"
        )
    return path
