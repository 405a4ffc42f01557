#pragma once

// Runs dexplan-cli as a user would, but fenced: a time limit, and a memory limit so that an input
// that makes it allocate without bound fails its test instead of exhausting the machine.

#include <QByteArray>
#include <QElapsedTimer>
#include <QProcess>
#include <QProcessEnvironment>
#include <QStringList>

#include <sys/resource.h>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define DEXPLAN_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define DEXPLAN_TEST_SANITIZED 1
#endif
#endif

namespace reliability {

/// How much slower the sanitizer builds run: time limits are multiplied by it.
#ifdef DEXPLAN_TEST_SANITIZED
inline constexpr int kSlowdown = 8;
#else
inline constexpr int kSlowdown = 1;
#endif

struct CliRun {
    int exitCode = -1;
    bool finished = false;   ///< exited by itself within the time limit
    bool crashed = false;    ///< ended by a signal
    QByteArray out, err;
    qint64 elapsedMs = 0;
};

/// dexplan-cli with args, stopped after timeoutMs (times kSlowdown), with at most memoryMiB of memory.
inline CliRun runCli(const QStringList& args, int timeoutMs = 60000, long memoryMiB = 3072)
{
    timeoutMs *= kSlowdown;
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
#ifdef DEXPLAN_TEST_SANITIZED
    // A sanitizer reserves terabytes of address space: limit the resident size through its runtime.
    env.insert("ASAN_OPTIONS", QString("hard_rss_limit_mb=%1:detect_leaks=0:%2")
                                   .arg(memoryMiB)
                                   .arg(env.value("ASAN_OPTIONS")));
#else
    const rlim_t bytes = static_cast<rlim_t>(memoryMiB) << 20;
    p.setChildProcessModifier([bytes] {
        const rlimit limit{bytes, bytes};
        ::setrlimit(RLIMIT_AS, &limit);
    });
#endif
    p.setProcessEnvironment(env);
    QElapsedTimer clock;
    clock.start();
    p.start(QStringLiteral(DEXPLAN_CLI), args);
    CliRun r;
    r.finished = p.waitForFinished(timeoutMs);
    if (!r.finished) {
        p.kill();
        p.waitForFinished(10000);
    }
    r.elapsedMs = clock.elapsed();
    r.crashed = r.finished && p.exitStatus() == QProcess::CrashExit;
    r.exitCode = r.finished && !r.crashed ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

} // namespace reliability
