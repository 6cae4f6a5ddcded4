"""Differential tests of per-vertex lit colors: Mesa 22.3 (OSMesa, GL feedback) vs fixedgl.

``lit_states`` describes a lighting state as plain data and applies it to either GL module;
``mesa_worker`` is the script that lights the states with real Mesa in a subprocess;
``mesa_runner`` starts it; ``test_lit_colors`` compares.
"""
