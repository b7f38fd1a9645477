# Shipped graphs: every one validates (so every node type they use is
# registered and linked), and the quick start gives its known answer.
grounded_add_test(test_graphs SOURCES shipped_graphs_test.cc LIBS grounded_engine grounded_nodes LABELS graph)
# The chapter graphs end to end on the simulation at small trial counts (needs the CLI for the
# SIGKILL test).
grounded_add_test(test_chapters SOURCES chapters_test.cc LIBS grounded_engine grounded_nodes LABELS graph)
add_dependencies(test_chapters grounded)
# Chapter 5's follow-up graphs (ch5_experience, ch5_robustness) on the data a tiny ch5_multimodal run saved.
grounded_add_test(test_ch5_followups SOURCES ch5_followups_test.cc LIBS grounded_engine grounded_nodes LABELS graph)
# Chapter 5's visual model taught the true classes: the depth crops tell the novel objects apart.
grounded_add_test(test_visual_model SOURCES visual_model_test.cc LIBS grounded_engine grounded_nodes LABELS graph)
