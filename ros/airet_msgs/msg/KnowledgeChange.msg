# An update of the knowledge base: one subject's asserted facts added and removed.
time stamp
uint64 version        # the knowledge base's version after the update
string subject        # local name
string[] added        # "property value", prefixed names / Turtle literals
string[] removed
string cause          # fault_topic | report_fault | report_repair | set_knowledge | mission
