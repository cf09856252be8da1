# What bench/lts.sh and bench/lts-mpi.sh share (sourced, not run): in the current folder, the
# example's case with half the lines by SAM and half quasi-static (so both tension methods are
# timed; SAM on six lines without buoys or clumps, where it applies) as case.toml, a storm season
# of N records at the design storm's direction as season.env (Hs 2-10 m, Tp from the wave
# steepness, wind and current with the waves; awk: deterministic, no numpy needed), and $picks,
# items of every pick group.
# Usage: . bench/lts-season.sh EXAMPLE_DIR N
lts_season_example=$1
lts_season_records=$2
sed -e "s|\"mooring.mim\"|\"$lts_season_example/mooring.mim\"|" \
    -e "s|\"vessel.mos\"|\"$lts_season_example/vessel.mos\"|" "$lts_season_example/case.toml" > case.toml
printf '\n[tension]\nmethod = "quasi-static"\nlines = { "1" = "sam", "2" = "sam", "3" = "sam", "5" = "sam", "8" = "sam", "10" = "sam" }\n' >> case.toml
awk -v n="$lts_season_records" 'BEGIN {
    for (k = 1; k <= n; k++) {
        hs = 2 + 8 * ((k * 7919) % 1000) / 999
        printf "2020 %d %d %d %d WA JO %.2f %.2f / 3.3 / / 180 0 WI I %.1f 10 180 CU %.2f 180 0\n",
               int((k - 1) / 248) % 12 + 1, int((k - 1) / 8) % 31 + 1, ((k - 1) % 8) * 3, k,
               hs, 4.5 * sqrt(hs), 3 * hs, 0.1 * hs
    }
}' > season.env
picks="TIME1 on ENVFIL;TIME5 on ENVFIL;HS on ENVFIL;Pretension, kN, line 1;X_pos Equilibrium;YAW      Equilibrium"
picks="$picks;Total environmental force,;Max total tension, kN, line *;Min total tension, kN, line 1"
picks="$picks;Surge WF Max;Surge LF Max;Yaw LF StD;Mooring force surge, kN"
