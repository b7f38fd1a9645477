# Shipped graphs: every one validates (so every node type they use is
# registered and linked), and the quick start gives its known answer.
grounded_add_test(test_graphs SOURCES shipped_graphs_test.cc LIBS grounded_engine grounded_nodes LABELS graph)
