{# The parts of spore-kit's per-element loops (stateupdate.cpp, dense_pairs/stateupdate.cpp). #}
{% macro scalar_part() %}
    //// MAIN CODE ////////////
    // scalar code
    const size_t _vectorisation_idx = -1;
    {{scalar_code|autoindent}}

    const int _N = {{constant_or_scalar('N', variables['N'])}};
{% endmacro %}

{% macro plain_loop() %}
    #pragma GCC ivdep
    for(int _idx=0; _idx<_N; _idx++)
    {
        // vector code
        const size_t _vectorisation_idx = _idx;
        {{vector_code|autoindent}}
    }
{% endmacro %}
