# One fact of the knowledge base.
string subject        # prefixed name
string property
string value          # prefixed name or Turtle literal
bool inferred         # entailed rather than asserted
