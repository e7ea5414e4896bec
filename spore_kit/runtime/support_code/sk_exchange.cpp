
#include <cstdint>
#include <cstdlib>
typedef int (*_sk_callback_t)(int64_t);
static _sk_callback_t _sk_callback = 0;
static inline int sk_exchange(int64_t k) {
    if (!_sk_callback) {
        const char* address = getenv("SK_EXCHANGE_CALLBACK");
        _sk_callback = address ? (_sk_callback_t) strtoull(address, 0, 10) : 0;
    }
    if (!_sk_callback || _sk_callback(k) != 0)
        Network::_globally_stopped = true;
    return 0;
}
