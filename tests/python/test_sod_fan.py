"""The Sod rarefaction fan at ci cost (issue 19): the fan's share of L1(v_x) converges at first
order and stays within the peer's paper-size fan carried to the resolution by that order.

The fan is smooth except at its head and tail, where the exact v_x has kinks; a kernel of
support H smooths a kink over ~H, so the L1 error of the region goes as H ~ 1 / n_left: first
order. The fan's share, as docs/sod.md's peer comparison measures it: sum over the particles
with 0.5 < x < 1.0 of |v_x - v_x,exact|, divided by the particles of the L1 window 0.5 < x < 1.5.
Measured with params/sod.param (pressure-entropy, the make_sod.py --kernel-consistent-u
lattices; 2026-12-25): 0.0219, 0.0152, 0.0115, 0.0081 at n_left 8, 12, 16, 24 (full tubes), local
orders 0.90, 0.97, 0.87 between neighbouring sizes (docs/sod.md). The peer (SWIFT's pressure-entropy scheme) has 0.0084 at n_left 24 on its run of this
tube (its snapshot written at t = 0.2, docs/sod.md); carried by first order that is
0.0084 * 24 / n_left, the bound at each size here.

Two runs, 2304 particles (n_left 8) and 4608 (n_left 16 on the 0.25 cross-section, whose planar
flow is the full tube's per particle, test_sod_cross_section.py): a few seconds.
"""
import pytest

from psph_tools.param_file import physics_parameters
from psph_tools.snapshot import load_snapshot
from psph_tools.sod import l1_errors, sod_fields

GAMMA = 5.0 / 3.0
PEER_FAN_AT_24 = 0.0084   # the peer's fan share of L1(v_x) at n_left 24 (module docstring)
# First order expected; the measured local orders fall 0.03-0.13 below it (the sizes are not quite
# asymptotic), so a fan that converges at less than 0.8 between n_left 8 and 16 has changed.
MIN_ORDER = 0.8
SIZES = {8: 0.5, 16: 0.25}  # n_left: cross-section


def fan_share(snap, fan=(0.5, 1.0)):
    """The fan's share of L1(v_x) (module docstring): its L1 over its own particles, weighted by
    their share of the window's."""
    x, fields = sod_fields(snap, GAMMA)
    (_, fan_v_x, _), in_fan = l1_errors(x, fields, snap.time, GAMMA, window=fan)
    _, in_window = l1_errors(x, fields, snap.time, GAMMA)
    return fan_v_x * in_fan / in_window


@pytest.fixture(scope="module")
def fan_errors(tmp_path_factory, run_psph):
    from conftest import ROOT
    from ics.make_sod import main as make_sod

    errors = {}
    for n_left, cross_section in SIZES.items():
        work = tmp_path_factory.mktemp(f"sod_fan_{n_left}")
        ic = work / "ic.hdf5"
        assert make_sod(["--n-left", str(n_left), "--num-ngb", "48", "--kernel-consistent-u",
                         "--cross-section", str(cross_section), str(ic)]) == 0
        params = dict(physics_parameters(ROOT / "params/sod.param"), TimeBetSnapshot=0)
        snap = load_snapshot(run_psph(work, ic, threads=2, **params) / "snapshot_001.hdf5")
        errors[n_left] = fan_share(snap)
    print("fan share of L1(v_x) by n_left:", errors)
    return errors


@pytest.mark.parametrize("n_left", SIZES)
def test_fan_within_the_peers_carried_by_first_order(fan_errors, n_left):
    assert fan_errors[n_left] <= PEER_FAN_AT_24 * 24 / n_left


def test_fan_converges_at_first_order(fan_errors):
    import math

    order = math.log(fan_errors[8] / fan_errors[16]) / math.log(2.0)
    assert order >= MIN_ORDER
