"""``ltlkit reputation SPEC [--db FILE] [--plot FILE]``: print DRM, Ω and Ψ tables and
the learned ranking beside the hidden reliabilities.

A reading verb: it reads the reputation ledger (``--db FILE``, or the one beside
SPEC if there is one) and writes none unless ``--create-db`` asks (docs/cli.md).
"""

from __future__ import annotations

import argparse
import json
from typing import TYPE_CHECKING, Any

from ltlkit.cli import EXIT_STATUS_HELP
from ltlkit.cli._atomic import replacing
from ltlkit.cli._common import add_db_option, add_format_option, add_output_option, option_groups

if TYPE_CHECKING:
    from reputation.ranking import Ranking
    from reputation.state import ReputationState

__all__ = ["register", "state_json"]


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add the ``reputation`` verb."""
    p = subparsers.add_parser(
        "reputation",
        help="show a mission's reputation state; plot the attenuation curves",
        description=(
            "Print the direct reputation matrix (DRM), the individual reputations Ω "
            "and the group reputations Ψ of the mission spec SPEC, from its ledger "
            "(--db FILE, or SPEC.ledger.sqlite beside SPEC if there is one) or, if "
            "none, from the spec, and the learned ranking (mean Γ over the other "
            "robots, Ω, the beta baseline's E) beside the hidden reliabilities when the "
            "spec gives them, with Spearman's ρ.  Nothing is written unless "
            "--create-db is given.  --plot FILE draws Characteristic 2's attenuation "
            "curves (k = 0.1 ... 0.4)."
        ),
        epilog=EXIT_STATUS_HELP,
    )
    groups = option_groups(p)
    groups.input.add_argument("spec", metavar="SPEC", help="mission spec file (TOML)")
    add_db_option(groups.input, records=False)
    groups.processing.add_argument(
        "--time", metavar="T", type=float, default=None,
        help="evaluate Ψ and the ranking at time T (s; default: the ledger's clock)",
    )
    add_format_option(groups.output)
    add_output_option(groups.output)
    groups.output.add_argument(
        "--plot", metavar="FILE", default=None, help="write the curves (.png, .svg, .pdf)"
    )
    p.set_defaults(func=run)


def state_json(state: ReputationState, t: float | None, ranking: Ranking) -> dict[str, Any]:
    """The state and the ranking as plain data (the ``--format json`` schema)."""
    from reputation.queries import group_matrix

    when = state.clock if t is None else t
    return {
        "time": when,
        "rounds": state.rounds,
        "dynamics": state.params.dynamics,
        "robots": list(state.robots),
        "groups": list(state.groups),
        "drm": [[float(x) for x in row] for row in state.drm],
        "omega": [float(x) for x in state.omega],
        "units": list(state.units),
        "psi": [[float(x) for x in row] for row in group_matrix(state, when)],
        "ranking": [
            {
                "robot": name,
                "standing": ranking.standing[k],
                "omega": ranking.omega[k],
                "beta": ranking.beta[k],
                **(
                    {}
                    if ranking.reliability is None
                    else {"reliability": ranking.reliability[k]}
                ),
            }
            for k, name in enumerate(ranking.robots)
        ],
        "spearman_rho": ranking.rho,
    }


def run(args: argparse.Namespace) -> int:
    from ltlkit.spec import load_mission
    from reputation.plot import plot_attenuation
    from reputation.ranking import learned_ranking
    from reputation.verbs import (
        format_ranking,
        format_state,
        hidden_reliabilities,
        reputation_spec,
    )

    state = reputation_spec(args.spec, db=args.db, create=args.create_db)
    reliability = hidden_reliabilities(load_mission(args.spec), state)
    ranking = learned_ranking(state, args.time, reliability)
    if args.format == "json":
        doc = state_json(state, args.time, ranking)
    else:
        print(format_state(state, args.time))
        print("\n" + format_ranking(ranking, state.params.dynamics))
    if args.plot:
        with replacing(args.plot, "the plot", default_suffix=".png", make_folder=False) as temp:
            plot_attenuation(temp, state.params)
        if args.format == "json":
            doc["plot"] = args.plot
        else:
            print(f"\nattenuation curves written to {args.plot}")
    if args.format == "json":
        print(json.dumps(doc, indent=2, ensure_ascii=False))
    return 0
