
static inline double sk_kept(const double w, const double w_old, const long long upd) {
    return (w == 0 && (w_old > 0 || upd == 0)) ? 0.0 : 1.0;
}
