# What the switches between meshes do to the loads (Allrun, after the run):
#   awk -v switches="0.284 0.608 ..." -v t0=T -v t1=2T -f switchTransients.awk \
#       postProcessing/hydroLoads/<start>/body.dat ...      (every segment's table, any order)
# At each switch time ts the flow is mapped onto another mesh (another discretisation of the
# body, placed by its own skin weights), and the first step there, at ts + dt, carries a
# transient. Prints per switch the total force's magnitude at ts - dt, ts, ts + dt, ts + 2 dt
# (N), and at the end the water's work on the body over [t0, t1] (J, the integral of
# power [W]) and the part of it that the first steps after the switches in that window add
# beyond the linear extrapolation of the two steps before each switch.
BEGIN { FS = "\t"; n = split(switches, s, " ") }
/^#/ { if ($0 ~ /time \[s\]/) for (i = 1; i <= NF; ++i) { c = $i; sub(/^# */, "", c); col[c] = i }; next }
NF > 1 {
    t = $1 + 0; key = sprintf("%.6f", t)
    fx = $col["force.x [N]"]; fy = $col["force.y [N]"]; fz = $col["force.z [N]"]
    F[key] = sqrt(fx * fx + fy * fy + fz * fz); P[key] = $col["power [W]"]; T[key] = t
}
function at(t) { return sprintf("%.6f", t) }
END {
    m = 0; for (k in T) times[++m] = T[k]
    for (i = 2; i <= m; ++i) { v = times[i]; for (j = i - 1; j >= 1 && times[j] > v; --j) times[j + 1] = times[j]; times[j + 1] = v }
    dt = times[2] - times[1]
    W = 0
    for (i = 2; i <= m; ++i) if (times[i] > t0 + 1e-9 && times[i] < t1 + 1e-9) W += 0.5 * (P[at(times[i])] + P[at(times[i - 1])]) * dt
    extra = 0; worst = 0
    for (k = 1; k <= n; ++k) {
        ts = s[k] + 0
        a = at(ts - dt); b = at(ts); c = at(ts + dt); d = at(ts + 2 * dt)
        if (!(a in F) || !(b in F) || !(c in F) || !(d in F)) continue
        printf "    switch at %s s: |F| %.3g, %.3g, then %.3g, %.3g N (steps before and after)\n", s[k], F[a], F[b], F[c], F[d]
        r = F[c] / (F[b] > 1e-12 ? F[b] : 1e-12); if (r > worst) worst = r
        if (ts > t0 - 1e-9 && ts < t1 - 1e-9) extra += (P[c] - (2 * P[b] - P[a])) * dt
    }
    printf "    largest |F| ratio, first step after a switch over the step before it: %.3g\n", worst
    printf "    water's work on the body over [%g, %g] s: %.4g J; beyond extrapolation at the switches' first steps: %.3g J (%.2g %%)\n", \
        t0, t1, W, extra, (W != 0 ? 100 * extra / W : 0)
}
