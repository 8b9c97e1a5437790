# Generated from idl/flight.idl (filled by the bus work).
