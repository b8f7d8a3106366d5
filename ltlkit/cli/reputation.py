"""``ltlkit reputation SPEC [--db FILE] [--plot FILE]``: print DRM, Ω and Ψ tables and
the learned ranking beside the hidden reliabilities."""

from __future__ import annotations

import argparse

from ltlkit.cli import EXIT_STATUS_HELP
from ltlkit.cli._atomic import replacing
from ltlkit.cli._common import add_output_option

__all__ = ["register"]


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "reputation",
        help="show a mission's reputation state; plot the attenuation curves",
        description=(
            "Print the direct reputation matrix (DRM), the individual reputations Ω "
            "and the group reputations Ψ of the mission spec SPEC, from its ledger "
            "(--db, default beside SPEC) or, if none, from the spec, and the learned "
            "ranking (mean Γ over the other robots, Ω, the beta baseline's E) beside "
            "the hidden reliabilities when the spec gives them, with Spearman's ρ.  "
            "--plot FILE draws Characteristic 2's attenuation curves (k = 0.1 ... 0.4)."
        ),
        epilog=EXIT_STATUS_HELP,
    )
    p.add_argument("spec", metavar="SPEC", help="mission spec file (TOML)")
    p.add_argument("--db", metavar="FILE", default=None, help="reputation ledger (SQLite)")
    p.add_argument(
        "--plot", metavar="FILE", default=None, help="write the curves (.png, .svg, .pdf)"
    )
    p.add_argument("--time", metavar="T", type=float, default=None, help="evaluate Ψ at time T (s)")
    add_output_option(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ltlkit.spec import load_mission
    from reputation.plot import plot_attenuation
    from reputation.ranking import learned_ranking
    from reputation.report import (
        format_ranking,
        format_state,
        hidden_reliabilities,
        reputation_spec,
    )

    state = reputation_spec(args.spec, db=args.db)
    print(format_state(state, args.time))
    reliability = hidden_reliabilities(load_mission(args.spec), state)
    ranking = learned_ranking(state, args.time, reliability)
    print("\n" + format_ranking(ranking, state.params.dynamics))
    if args.plot:
        with replacing(args.plot, "the plot", default_suffix=".png", make_folder=False) as temp:
            plot_attenuation(temp, state.params)
        print(f"\nattenuation curves written to {args.plot}")
    return 0
