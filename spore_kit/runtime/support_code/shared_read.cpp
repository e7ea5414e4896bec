{% include 'shared_map.cpp' %}
static inline {{ cpptype }} {{ name }}(int i, int64_t k, int n) {
    {{ cpptype }}* b = _sk_map_{{ name }}();
    return b[(k % (_sk_len_{{ name }} / n)) * n + i];
}
