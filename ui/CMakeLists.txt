# shadestep_ui: Dear ImGui panels over core data (no window code). Built by the visualizer issue;
# nothing here yet, so no target is defined.
