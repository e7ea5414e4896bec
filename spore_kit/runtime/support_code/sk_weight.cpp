{# exp(x) = 2^k exp(r): k the integer nearest x/ln2, r = x - k ln2 with ln2 in two parts (Cody and
Waite), |r| <= ln2/2; exp(r) by its Taylor series to r^13 (the truncation is below 2^-60
relative); 2^k built in the exponent bits through 1.5*2^52, whose double holds k in its low
bits. x is clamped to [-708, 709], where 2^k is a normal double. Every step is an explicit
fused multiply-add, so that -ffast-math (Brian2's flags) cannot reassociate the reduction and
the result does not depend on the compiler's contraction choices. #}
static inline double sk_exp(double x) {
    x = x < -708.0 ? -708.0 : (x > 709.0 ? 709.0 : x);
    const double k = __builtin_nearbyint(x * 1.4426950408889634);
    const double r = __builtin_fma(-k, 1.90821492927058770002e-10, __builtin_fma(-k, 6.93147180369123816490e-01, x));
    double p = 1.0 / 6227020800.0;
    p = __builtin_fma(p, r, 1.0 / 479001600.0);
    p = __builtin_fma(p, r, 1.0 / 39916800.0);
    p = __builtin_fma(p, r, 1.0 / 3628800.0);
    p = __builtin_fma(p, r, 1.0 / 362880.0);
    p = __builtin_fma(p, r, 1.0 / 40320.0);
    p = __builtin_fma(p, r, 1.0 / 5040.0);
    p = __builtin_fma(p, r, 1.0 / 720.0);
    p = __builtin_fma(p, r, 1.0 / 120.0);
    p = __builtin_fma(p, r, 1.0 / 24.0);
    p = __builtin_fma(p, r, 1.0 / 6.0);
    p = __builtin_fma(p, r, 0.5);
    p = __builtin_fma(p, r, 1.0);
    p = __builtin_fma(p, r, 1.0);
    const double shifted = k + 6755399441055744.0;
    unsigned long long bits;
    __builtin_memcpy(&bits, &shifted, 8);
    bits = (bits + 1023) << 52;
    double scale;
    __builtin_memcpy(&scale, &bits, 8);
    return p * scale;
}
static inline double sk_weight(const double theta, const double w0, const double theta0) {
    const double w = w0 * sk_exp(theta - theta0);
    return theta >= 0 ? w : 0.0;
}
