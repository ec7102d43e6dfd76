/* Test-only stand-in for Windows 10's bcryptprimitives.dll, which wine 8 does not have.
 * Rust's std (1.78 and later) fills its random hash keys with ProcessPrng from that DLL; here
 * it forwards to advapi32's RtlGenRandom (exported as SystemFunction036), which wine has.
 * Built beside the test host by `fmu-build --test-hosts`; never part of TriWheel.fmu. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG n = length > 0x7fffffff ? 0x7fffffff : (ULONG)length;
        if (!SystemFunction036(data, n)) return FALSE;
        data += n;
        length -= n;
    }
    return TRUE;
}
