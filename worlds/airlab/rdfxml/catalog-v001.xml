<?xml version="1.0" encoding="UTF-8" standalone="no"?>
<!-- Protégé / OASIS XML catalog for the RDF/XML copy of the AIR-lab store: resolves owl:imports to local files
     (never the network). Open airlab.rdf in Protégé to see the whole store with the TBox. -->
<catalog prefer="public" xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog">
    <uri id="Airet TBox" name="http://purl.org/airet/ontology" uri="../../../ontology/rdfxml/airet.rdf"/>
    <uri id="AIR-lab store" name="http://purl.org/airet/airlab" uri="airlab.rdf"/>
    <uri id="AIR-lab robots" name="http://purl.org/airet/airlab/robots" uri="robots.rdf"/>
    <uri id="AIR-lab priors" name="http://purl.org/airet/airlab/priors" uri="priors.rdf"/>
    <uri id="AIR-lab actions" name="http://purl.org/airet/airlab/actions" uri="actions.rdf"/>
    <uri id="AIR-lab products" name="http://purl.org/airet/airlab/products" uri="products.rdf"/>
    <uri id="AIR-lab places" name="http://purl.org/airet/airlab/places" uri="places.rdf"/>
</catalog>
