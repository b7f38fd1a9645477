graph: g
nodes:
  - include: parts/not_there.yaml
