/* Hide AVX-512 (and AMX, AVX512-BF16/FP16) from every library in a process, so that an AVX-512 machine runs the
 * kernels an AVX2-only CPU gets: the speed bench of an AVX2 target on the hardware at hand (tests/bench/as_avx2.py
 * builds it and runs a command under it; LD_PRELOAD).
 *
 * How: Linux's CPUID faulting (arch_prctl(ARCH_SET_CPUID, 0), where /proc/cpuinfo lists "cpuid_fault") makes every
 * CPUID instruction of this process raise SIGSEGV; the handler runs the real CPUID with faulting briefly off, clears
 * the AVX-512 feature bits and steps over the instruction. Libraries choose their kernels from CPUID (oneDNN, MKL,
 * ONNX Runtime's MLAS, OpenVINO, cpuinfo, numpy), so all of them take their AVX2 paths. The setting is inherited
 * by threads and forks and reset by execve, where LD_PRELOAD installs it again. glibc's loader reads CPUID before
 * this library starts, so only glibc's own string functions still use AVX-512.
 *
 * The program's own SIGSEGV handlers (Python's faulthandler, for one) are kept: sigaction/signal for SIGSEGV are
 * recorded rather than installed, and a fault that is not CPUID goes to the handler the program asked for.
 * HIDE_AVX512_REPORT=1 prints, at exit, how many CPUID instructions were answered.
 */
#define _GNU_SOURCE
#include <asm/prctl.h>
#include <cpuid.h>
#include <dlfcn.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/syscall.h>
#include <ucontext.h>
#include <unistd.h>

/* CPUID leaf 7, sub-leaf 0: EBX avx512f dq ifma pf er cd bw vl; ECX avx512_vbmi vbmi2 vnni bitalg vpopcntdq;
 * EDX avx512_4vnniw 4fmaps vp2intersect, amx-bf16, avx512_fp16, amx-tile, amx-int8. Sub-leaf 1: EAX avx512_bf16. */
#define L7_EBX ((1u << 16) | (1u << 17) | (1u << 21) | (1u << 26) | (1u << 27) | (1u << 28) | (1u << 30) | (1u << 31))
#define L7_ECX ((1u << 1) | (1u << 6) | (1u << 11) | (1u << 12) | (1u << 14))
#define L7_EDX ((1u << 2) | (1u << 3) | (1u << 8) | (1u << 22) | (1u << 23) | (1u << 24) | (1u << 25))
#define L7S1_EAX (1u << 5)
/* Leaf 0xD sub-leaf 0, EAX: the XSAVE state components the CPU supports; 5-7 are AVX-512's, 17-18 AMX's. */
#define LD_EAX ((1u << 5) | (1u << 6) | (1u << 7) | (1u << 17) | (1u << 18))

typedef int (*sigaction_fn)(int, const struct sigaction *, struct sigaction *);

static sigaction_fn real_sigaction;
static struct sigaction program_segv; /* what the program asked for (or had before this library started) */
static int installed;
static volatile long answered;

static long set_cpuid(unsigned long enabled) { return syscall(SYS_arch_prctl, ARCH_SET_CPUID, enabled); }

static void hide(uint32_t leaf, uint32_t sub, uint32_t r[4]) {
  if (leaf == 7 && sub == 0) {
    r[1] &= ~L7_EBX;
    r[2] &= ~L7_ECX;
    r[3] &= ~L7_EDX;
  } else if (leaf == 7 && sub == 1) {
    r[0] &= ~L7S1_EAX;
  } else if (leaf == 0xD && sub == 0) {
    r[0] &= ~LD_EAX;
  }
}

static void pass_on(int sig, siginfo_t *si, void *ctx) {
  struct sigaction h = program_segv;
  if ((h.sa_flags & SA_SIGINFO) && h.sa_sigaction != NULL) {
    h.sa_sigaction(sig, si, ctx);
  } else if (h.sa_handler == SIG_IGN) {
    return;
  } else if (h.sa_handler != SIG_DFL) {
    h.sa_handler(sig);
  } else {
    /* the default action: returning re-runs the faulting instruction, which now ends the process as it would have */
    struct sigaction dfl;
    memset(&dfl, 0, sizeof dfl);
    dfl.sa_handler = SIG_DFL;
    real_sigaction(SIGSEGV, &dfl, NULL);
  }
}

static void on_segv(int sig, siginfo_t *si, void *ctx_) {
  ucontext_t *ctx = (ucontext_t *)ctx_;
  greg_t *g = ctx->uc_mcontext.gregs;
  /* A faulted CPUID is a general-protection fault (SI_KERNEL) at the instruction 0F A2; a page fault is
   * SEGV_MAPERR/ACCERR and its RIP may not be readable, so only a #GP's bytes are looked at. */
  if (si->si_code == SI_KERNEL) {
    const unsigned char *ip = (const unsigned char *)g[REG_RIP];
    if (ip[0] == 0x0F && ip[1] == 0xA2) {
      uint32_t leaf = (uint32_t)g[REG_RAX], sub = (uint32_t)g[REG_RCX], r[4];
      set_cpuid(1);
      __cpuid_count(leaf, sub, r[0], r[1], r[2], r[3]);
      set_cpuid(0);
      hide(leaf, sub, r);
      g[REG_RAX] = r[0];
      g[REG_RBX] = r[1];
      g[REG_RCX] = r[2];
      g[REG_RDX] = r[3];
      g[REG_RIP] += 2;
      answered++;
      return;
    }
  }
  pass_on(sig, si, ctx_);
}

int sigaction(int sig, const struct sigaction *act, struct sigaction *old) {
  if (real_sigaction == NULL) real_sigaction = (sigaction_fn)dlsym(RTLD_NEXT, "sigaction");
  if (sig != SIGSEGV || !installed) return real_sigaction(sig, act, old);
  if (old != NULL) *old = program_segv;
  if (act != NULL) program_segv = *act;
  return 0;
}

sighandler_t signal(int sig, sighandler_t handler) {
  struct sigaction act, old;
  memset(&act, 0, sizeof act);
  act.sa_handler = handler;
  act.sa_flags = SA_RESTART;
  sigemptyset(&act.sa_mask);
  if (sigaction(sig, &act, &old) != 0) return SIG_ERR;
  return old.sa_handler;
}

static void report(void) {
  if (getenv("HIDE_AVX512_REPORT") != NULL) fprintf(stderr, "hide_avx512: %ld CPUID answered\n", answered);
}

__attribute__((constructor)) static void start(void) {
  real_sigaction = (sigaction_fn)dlsym(RTLD_NEXT, "sigaction");
  struct sigaction act;
  memset(&act, 0, sizeof act);
  act.sa_sigaction = on_segv;
  act.sa_flags = SA_SIGINFO;
  sigemptyset(&act.sa_mask);
  if (real_sigaction(SIGSEGV, &act, &program_segv) != 0 || set_cpuid(0) != 0) {
    fprintf(stderr, "hide_avx512: this CPU or kernel has no CPUID faulting (no cpuid_fault in /proc/cpuinfo)\n");
    _exit(3);
  }
  installed = 1;
  atexit(report);
}
