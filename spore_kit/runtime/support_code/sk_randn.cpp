
#include <cmath>
#include <cstdint>
#define SK_LANES 4
#define SK_BATCH 256
extern "C" {  // the generator's state, found by its symbol for checkpoints (library_state.py)
struct sk_normal_state_t {
    uint64_t lanes[4][SK_LANES];  // word w of lane l's xoshiro256++ at [w][l]
    uint64_t s[4];                // the scalar stream of the slow paths
    double batch[SK_BATCH];       // drawn, not yet handed out: batch[next..]
    int64_t next, seeded;
};
__attribute__((weak)) sk_normal_state_t sk_normal_state = {};
__attribute__((weak)) extern const int64_t sk_normal_state_size = sizeof(sk_normal_state_t);
}
namespace sk_normal {
typedef uint64_t u64x4 __attribute__((vector_size(32)));
typedef int64_t i64x4 __attribute__((vector_size(32)));
typedef double f64x4 __attribute__((vector_size(32)));
static sk_normal_state_t& st = sk_normal_state;
static double x[129], ratio[128];
static bool ready = false;  // the ziggurat's tables
static const double R = 3.442619855899, V = 9.91256303526217e-3;  // 128-layer ziggurat
static inline uint64_t rotl(uint64_t v, int k) { return (v << k) | (v >> (64 - k)); }
static inline u64x4 rotl4(u64x4 v, int k) { return (v << k) | (v >> (64 - k)); }
static inline uint64_t next() {  // xoshiro256++, the scalar stream
    uint64_t* const s = st.s;
    const uint64_t result = rotl(s[0] + s[3], 23) + s[0], t = s[1] << 17;
    s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3]; s[2] ^= t; s[3] = rotl(s[3], 45);
    return result;
}
static inline double uniform() { return ((next() >> 11) + 0.5) * 1.1102230246251565e-16; }  // in (0, 1)
static uint64_t splitmix(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL; z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}
static void init() {
    if (!st.seeded) {  // splitmix64 of draws from Brian2's seeded generator
        uint64_t* words[4 * SK_LANES + 4];
        for (int w = 0; w < 4; w++) for (int l = 0; l < SK_LANES; l++) words[w * SK_LANES + l] = &st.lanes[w][l];
        for (int w = 0; w < 4; w++) words[4 * SK_LANES + w] = &st.s[w];
        for (int k = 0; k < 4 * SK_LANES + 4; k++)
            *words[k] = splitmix((uint64_t)(brian::_random_generators[0].rand() * 9007199254740992.0) + 0x9E3779B97F4A7C15ULL * (k + 1));
        st.next = SK_BATCH;
        st.seeded = 1;
    }
    double f = exp(-0.5 * R * R);
    x[0] = V / f; x[1] = R; x[128] = 0;
    for (int i = 2; i < 128; i++) { x[i] = sqrt(-2 * log(V / x[i - 1] + f)); f = exp(-0.5 * x[i] * x[i]); }
    for (int i = 0; i < 128; i++) ratio[i] = x[i + 1] / x[i];
    ready = true;
}
static double tail(bool negative) {  // the normal beyond R, exactly
    double a, b;
    do { a = log(uniform()) / R; b = log(uniform()); } while (-2 * b < a * a);
    return negative ? a - R : R - a;
}
static double finish(int i, double u);
static double attempt() {  // one whole ziggurat draw on the scalar stream
    const uint64_t bits = next();
    const int i = bits & 0x7F;
    const double u = 2 * (((bits >> 11) + 0.5) * 1.1102230246251565e-16) - 1;
    return fabs(u) < ratio[i] ? u * x[i] : finish(i, u);
}
static double finish(int i, double u) {  // an attempt in layer i at u that missed the layer's core
    if (i == 0) return tail(u < 0);
    const double z = u * x[i];
    const double f0 = exp(-0.5 * (x[i] * x[i] - z * z)), f1 = exp(-0.5 * (x[i + 1] * x[i + 1] - z * z));
    return f1 + uniform() * (f0 - f1) < 1.0 ? z : attempt();
}
static void refill() {  // SK_BATCH normals, SK_LANES attempts at a time (layer from bits 0-6, u from 12-63)
    u64x4 s0, s1, s2, s3;
    __builtin_memcpy(&s0, st.lanes[0], 32); __builtin_memcpy(&s1, st.lanes[1], 32);
    __builtin_memcpy(&s2, st.lanes[2], 32); __builtin_memcpy(&s3, st.lanes[3], 32);
    const u64x4 exponent = {0x4330000000000000ULL, 0x4330000000000000ULL, 0x4330000000000000ULL, 0x4330000000000000ULL};
    for (int j = 0; j < SK_BATCH; j += SK_LANES) {
        const u64x4 bits = rotl4(s0 + s3, 23) + s0, t = s1 << 17;
        s2 ^= s0; s3 ^= s1; s1 ^= s2; s0 ^= s3; s2 ^= t; s3 = rotl4(s3, 45);
        f64x4 k;  // bits 12-63 as a double in [0, 2^52): 2^52 + k through the exponent bits, minus 2^52
        const u64x4 k_bits = (bits >> 12) | exponent;
        __builtin_memcpy(&k, &k_bits, 32);
        const f64x4 u = (k - 4503599627370496.0 + 0.5) * 4.440892098500626e-16 - 1.0;  // in (-1, 1)
        f64x4 xi, ri;
        for (int l = 0; l < SK_LANES; l++) { xi[l] = x[bits[l] & 0x7F]; ri[l] = ratio[bits[l] & 0x7F]; }
        const f64x4 au = u < 0 ? -u : u;
        const i64x4 core = au < ri;
        const f64x4 z = u * xi;
        __builtin_memcpy(&st.batch[j], &z, 32);
        if (!(core[0] & core[1] & core[2] & core[3]))
            for (int l = 0; l < SK_LANES; l++)
                if (!core[l]) st.batch[j + l] = finish(bits[l] & 0x7F, u[l]);
    }
    __builtin_memcpy(st.lanes[0], &s0, 32); __builtin_memcpy(st.lanes[1], &s1, 32);
    __builtin_memcpy(st.lanes[2], &s2, 32); __builtin_memcpy(st.lanes[3], &s3, 32);
    st.next = 0;
}
static inline double draw() {
    if (__builtin_expect(st.next == SK_BATCH || !ready, 0)) {
        if (!ready) init();
        if (st.next == SK_BATCH) refill();
    }
    return st.batch[st.next++];
}
}
static inline double sk_randn(const int _vectorisation_idx) { return sk_normal::draw(); }
