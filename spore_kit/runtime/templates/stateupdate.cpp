{# Brian2's per-element loop (its stateupdate template), with the promise that its iterations
   are independent: for code that writes only the group's own per-element variables (see
   spore_kit/runtime/vector_loops.py). #}
{# USES_VARIABLES { N } #}
{# ALLOWS_SCALAR_WRITE #}
{% extends 'common_group.cpp' %}
{% import 'loops.cpp' as loops with context %}

{% block maincode %}
{{ loops.scalar_part() }}
{{ loops.plain_loop() }}
{% endblock %}
