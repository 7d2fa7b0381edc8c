// Progress of a long step (meshing, weights, a solver run) as "percent done and ETA" lines in
// the log, at most one every `interval` seconds of wall time (and always at the end):
//
//     Progress progress(log, "Meshing");              // or Progress(log, "...", interval)
//     for (i = 0; i < n; ++i) { ...; progress.report(double(i + 1) / n); }
//
// prints "Meshing: 42.0 % done, 12.3 s elapsed, ETA 17.0 s". The ETA extrapolates the mean
// rate so far. `detail` adds context, e.g. "time 0.25 of 1 s".
#pragma once

#include <chrono>
#include <iosfwd>
#include <string>

namespace aqua
{

class Progress
{
public:
    Progress(std::ostream& log, std::string what, double intervalSeconds = 5.0);

    //- Report `fraction` (0..1) done; prints if the interval has passed or fraction >= 1.
    void report(double fraction, const std::string& detail = "");

    //- Seconds since construction.
    double elapsed() const;

private:
    std::ostream& log_;
    std::string what_;
    double interval_;
    std::chrono::steady_clock::time_point start_;
    double lastPrinted_ = -1e300;
    bool finished_ = false;
};

} // namespace aqua
