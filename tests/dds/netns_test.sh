#!/usr/bin/env bash
# Two machines on one: the plant in one network namespace, the three robots in another, joined by
# a veth pair with addresses of the test's own (10.213.0.1/30 and 10.213.0.2/30). Sim 1 on the
# wall clock, each process on its side's veth (--network); with LOSS > 0, nftables drops that
# percentage of the packets leaving each end of the veth (the kernel here has no netem). The team
# must converge: every robot within 1.2 +- 0.1 m of the ball at the end, no collision.
# Needs root, ip (iproute2) and nft (nftables); creates its namespaces, veth and nft tables and
# always removes them (EXIT trap, also on failure). Traffic goes only to the test's addresses.
#   netns_test.sh COHORT REPO OUT LOSS
set -euo pipefail
COHORT=$1 REPO=$2 OUT=$3 LOSS=$4
source "$REPO/tests/dds/e2e_lib.sh"

[[ $(id -u) == 0 ]] || fail "needs root to create network namespaces (ip netns) and nft tables; run it as root"
command -v ip >/dev/null || fail "needs ip from iproute2 (apt-get install iproute2)"
command -v nft >/dev/null || fail "needs nft from nftables (apt-get install nftables)"

DURATION=8
NS_PLANT=cohort_plant_$$ NS_ROBOTS=cohort_robots_$$
VETH_PLANT=cohp$$ VETH_ROBOTS=cohr$$  # at most 15 characters
ADDR_PLANT=10.213.0.1 ADDR_ROBOTS=10.213.0.2
TABLE=cohort_loss_$$

cleanup() {
  local ns
  for ns in "$NS_PLANT" "$NS_ROBOTS"; do
    # Only processes this test started run in its namespaces.
    ip netns pids "$ns" 2>/dev/null | xargs -r kill -KILL 2>/dev/null || true
    ip netns exec "$ns" nft delete table inet "$TABLE" 2>/dev/null || true
  done
  stop_started
  ip link delete "$VETH_PLANT" 2>/dev/null || true  # still here if set-up failed half way
  ip netns delete "$NS_PLANT" 2>/dev/null || true
  ip netns delete "$NS_ROBOTS" 2>/dev/null || true
  if ip netns list | grep -q -e "$NS_PLANT" -e "$NS_ROBOTS"; then echo "warning: namespaces left" >&2; fi
}
trap cleanup EXIT
trap 'exit 1' INT TERM  # so that the EXIT trap runs on a signal too

rm -rf "$OUT" && mkdir -p "$OUT"
ip netns add "$NS_PLANT"
ip netns add "$NS_ROBOTS"
ip link add "$VETH_PLANT" type veth peer name "$VETH_ROBOTS"
ip link set "$VETH_PLANT" netns "$NS_PLANT"
ip link set "$VETH_ROBOTS" netns "$NS_ROBOTS"
ip -n "$NS_PLANT" addr add "$ADDR_PLANT/30" dev "$VETH_PLANT"
ip -n "$NS_ROBOTS" addr add "$ADDR_ROBOTS/30" dev "$VETH_ROBOTS"
for ns in "$NS_PLANT" "$NS_ROBOTS"; do ip -n "$ns" link set lo up; done
ip -n "$NS_PLANT" link set "$VETH_PLANT" up
ip -n "$NS_ROBOTS" link set "$VETH_ROBOTS" up

if ((LOSS > 0)); then
  for side in "$NS_PLANT:$VETH_PLANT" "$NS_ROBOTS:$VETH_ROBOTS"; do
    ns=${side%%:*} dev=${side#*:}
    ip netns exec "$ns" nft add table inet "$TABLE"
    ip netns exec "$ns" nft add chain inet "$TABLE" out "{ type filter hook output priority 0 ; }"
    ip netns exec "$ns" nft add rule inet "$TABLE" out oifname "$dev" numgen random mod 100 "<" "$LOSS" counter drop
  done
  note "nftables drops ${LOSS} % of the packets leaving each end of the veth"
fi

GRAPH=$REPO/graphs/paper/sim1_convergence.yaml
run_in() {  # run_in NAMESPACE VETH PROCESS: one process of the split Sim 1 on that side
  start "$3" ip netns exec "$1" "$COHORT" run "$GRAPH" --process "$3" --set clock.mode=wall \
    --duration "$DURATION" --network "$2" --record "$OUT/$3.mcap" -q
}
run_in "$NS_PLANT" "$VETH_PLANT" plant
for p in robot_1 robot_2 robot_3; do run_in "$NS_ROBOTS" "$VETH_ROBOTS" "$p"; done
for p in plant robot_1 robot_2 robot_3; do
  wait_end "$p" $((DURATION + 30)) || fail "$p failed: $(tail -n 5 "$OUT/$p.log")"
done
rx=$(ip -n "$NS_PLANT" -s link show dev "$VETH_PLANT" | awk '/RX:/ { getline; print $2; exit }')
note "the plant's veth received $rx packets from the robots' namespace"
((rx > 100)) || fail "only $rx packets crossed the veth"
if ((LOSS > 0)); then
  dropped=$(ip netns exec "$NS_PLANT" nft list table inet "$TABLE" | grep -o 'packets [0-9]*' | head -n 1)
  note "nftables on the plant's side: $dropped dropped"
fi

"$COHORT" metrics "$OUT/plant.mcap" --json >"$OUT/metrics.json"
robots_seen=$(awk '{ s = s $0 } END { n = split(s, parts, "\"id\": *"); print n - 1 }' "$OUT/metrics.json")
((robots_seen == 3)) || fail "the plant's recording has $robots_seen robots: $(cat "$OUT/metrics.json")"
expect_converged "$OUT/metrics.json" 1 2 3
grep -q '"collisions": 0,' "$OUT/metrics.json" || fail "collisions: $(cat "$OUT/metrics.json")"
echo "PASS"
