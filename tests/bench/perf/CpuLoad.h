// How much of the machine other processes used while a workload was measured:
// the benchmark shares its CPUs with whatever else runs, and a frame time taken
// while a compiler runs on one of two cores is worth little. /proc/stat gives the
// machine's busy time, /proc/self/stat this process's (all its threads, Mesa's
// included); the difference is the others'.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace tessera::bench::perf {

struct CpuSample {
    long long total = 0; ///< all CPUs' time, in clock ticks
    long long busy = 0;  ///< of which not idle (nor waiting for I/O)
    long long self = 0;  ///< of which this process's (user + system)
};

inline CpuSample sampleCpu() {
    CpuSample s;
    {
        std::ifstream in("/proc/stat");
        std::string cpu;
        long long v[8] = {};
        in >> cpu >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5] >> v[6] >> v[7];
        for (long long x : v)
            s.total += x;
        s.busy = s.total - v[3] - v[4]; // idle, iowait
    }
    {
        // Fields after the command name (in parentheses, which may hold spaces):
        // state is field 3, utime and stime fields 14 and 15.
        std::ifstream in("/proc/self/stat");
        std::string line;
        std::getline(in, line);
        std::istringstream rest(line.substr(line.rfind(')') + 2));
        std::string field;
        for (int i = 3; i <= 15 && rest >> field; ++i)
            if (i == 14 || i == 15) s.self += std::stoll(field);
    }
    return s;
}

/// The share of all CPUs' time between `a` and `b` that other processes used;
/// −1 when the interval is too short to tell (under 100 ticks of all CPUs
/// together, about half a second on two: one tick is then 1 %).
inline double othersShare(const CpuSample& a, const CpuSample& b) {
    const long long total = b.total - a.total;
    if (total < 100) return -1;
    const long long others = (b.busy - a.busy) - (b.self - a.self);
    return others > 0 ? static_cast<double>(others) / static_cast<double>(total) : 0;
}

} // namespace tessera::bench::perf
