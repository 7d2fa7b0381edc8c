# The time segments of a run on the meshes of system/bands (Allrun):
#   awk -v min=75 -v max=180 -v period=2.333 -v endTime=4.667 -v deltaT=0.002 -f bandSchedule.awk system/bands
# The elevation is scaptionMotion's triangle wave (reversalTime 0): min at t = 0, max at
# period/2. The switch between band b and b+1 is at the middle of their overlap, its times
# rounded to the time step. Prints one line per segment, in time order:
#     rest (deg)  start (s)  end (s)  elevation at start (deg)  elevation at end (deg)
# and fails naming the problem when the bands do not cover [min, max] or do not overlap.
function die(message) { print "bandSchedule.awk: " FILENAME ": " message > "/dev/stderr"; failed = 1; exit 1 }
function elevation(t,   u) { u = t / period - int(t / period); return u < 0.5 ? min + 2 * u * (max - min) : max - (2 * u - 1) * (max - min) }
function step(t) { return deltaT * int(t / deltaT + 0.5) }
/^[ \t]*\/\// { next }
{
    line = $0
    gsub(/[();]/, " ", line)
    n = split(line, w, " ")
    if (n == 3 && w[1] ~ /^[0-9.]+$/) { ++nb; rest[nb] = w[1]; lo[nb] = w[2]; hi[nb] = w[3] }
}
END {
    if (failed) exit 1
    if (!nb) die("no band")
    if (lo[1] > min + 1e-9) die("the lowest band starts at " lo[1] " deg, above the motion's " min " deg")
    if (hi[nb] < max - 1e-9) die("the highest band ends at " hi[nb] " deg, below the motion's " max " deg")
    for (b = 1; b < nb; ++b) {
        if (rest[b + 1] <= rest[b]) die("the bands are not in increasing order of rest elevation")
        if (lo[b + 1] >= hi[b]) die("bands " rest[b] " and " rest[b + 1] " do not overlap (" hi[b] " <= " lo[b + 1] " deg)")
        s[b] = 0.5 * (lo[b + 1] + hi[b])
    }
    # the crossings of every switch elevation strictly inside (min, max), up and down, over the run
    nt = 0
    for (b = 1; b < nb; ++b) {
        if (s[b] <= min || s[b] >= max) continue
        tUp = 0.5 * period * (s[b] - min) / (max - min)
        for (c = 0; c * period < endTime; ++c) {
            t1 = step(c * period + tUp); t2 = step((c + 1) * period - tUp)
            if (t1 > 0 && t1 < endTime - 0.5 * deltaT) times[++nt] = t1
            if (t2 > 0 && t2 < endTime - 0.5 * deltaT) times[++nt] = t2
        }
    }
    for (i = 2; i <= nt; ++i) { v = times[i]; for (j = i - 1; j >= 1 && times[j] > v; --j) times[j + 1] = times[j]; times[j + 1] = v }
    times[0] = 0; times[nt + 1] = endTime
    for (i = 0; i <= nt; ++i) {
        a = times[i]; e = times[i + 1]
        mid = elevation(0.5 * (a + e))
        band = 1
        for (b = 1; b < nb; ++b) if (s[b] > min && s[b] < max && mid > s[b]) band = b + 1
        ea = elevation(a); ee = elevation(e)
        if (ea < lo[band] - 0.5 || ee < lo[band] - 0.5 || ea > hi[band] + 0.5 || ee > hi[band] + 0.5)
            die(sprintf("the segment %g-%g s (%.1f-%.1f deg) leaves band %s (%s-%s deg)", a, e, ea, ee, rest[band], lo[band], hi[band]))
        printf "%s\t%.10g\t%.10g\t%.2f\t%.2f\n", rest[band], a, e, ea, ee
    }
}
