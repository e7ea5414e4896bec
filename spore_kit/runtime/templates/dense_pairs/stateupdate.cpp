{# The per-element loop of `stateupdate.cpp` for synapses: where they connect every pre to every
   post neuron, pre-major (pair k = i*N_post + j), a loop over pre i around one over post j
   whose pair indices are the loop counters instead of loads from the index arrays, so that
   the inner loop reads the post neurons' variables contiguously and the pre neuron's once (no
   gathers), with the same arithmetic per pair; otherwise the loop of `stateupdate.cpp`. The
   layout is checked pair by pair whenever the number of synapses changes (Brian2 only adds
   synapses). See spore_kit/runtime/vector_loops.py. #}
{# USES_VARIABLES { N, N_pre, N_post, _synaptic_pre, _synaptic_post } #}
{# ALLOWS_SCALAR_WRITE #}
{% extends 'common_group.cpp' %}
{% import 'loops.cpp' as loops with context %}

{% block maincode %}
{{ loops.scalar_part() }}
    const int _n_pre = {{constant_or_scalar('N_pre', variables['N_pre'])}};
    const int _n_post = {{constant_or_scalar('N_post', variables['N_post'])}};
    {% set pre = get_array_name(variables['_synaptic_pre']) %}
    {% set post = get_array_name(variables['_synaptic_post']) %}
    static int _checked_N = -1;
    static bool _all_to_all = false;
    if (_N != _checked_N)
    {
        _all_to_all = _N == _n_pre * _n_post;
        for(int _idx=0; _all_to_all && _idx<_N; _idx++)
            _all_to_all = {{pre}}[_idx] == _idx / _n_post && {{post}}[_idx] == _idx % _n_post;
        _checked_N = _N;
    }
    if (_all_to_all)
    {
        for(int _i=0; _i<_n_pre; _i++)
        {
            #pragma GCC ivdep
            for(int _j=0; _j<_n_post; _j++)
            {
                // vector code
                const int _idx = _i*_n_post + _j;
                const size_t _vectorisation_idx = _idx;
                {{(vector_code|autoindent)|replace(pre ~ '[_idx]', '_i')|replace(post ~ '[_idx]', '_j')}}
            }
        }
    }
    else
    {
{{ loops.plain_loop() }}
    }
{% endblock %}
