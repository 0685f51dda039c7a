# One node of an action's Bayesian network (airet reason --json "factors").
string node      # the component it is the prior of, else the prior node's name
float64 value    # P(works | its sub-factors work), after faults and learning
string parent    # the first node (or the action) that depends on it
