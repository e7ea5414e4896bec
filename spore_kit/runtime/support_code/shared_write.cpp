{% include 'shared_map.cpp' %}
static inline int {{ name }}(int i, int64_t k, int n, {{ cpptype }} value) {
    {{ cpptype }}* b = _sk_map_{{ name }}();
    b[(k % (_sk_len_{{ name }} / n)) * n + i] = value;
    return 0;
}
