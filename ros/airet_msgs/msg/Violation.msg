# A hard constraint an action breaks or cannot decide (airet reason --json "violations").
string constraint   # the constraint individual's local name
string kind         # its most specific class, e.g. MaxGripWidth
string subject      # the participant whose quantity is compared
bool has_value
float64 value
bool has_limit
float64 limit
string message      # human-readable
string missing      # prefixed name of an absent property (undecidable), else empty
